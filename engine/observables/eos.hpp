#pragma once
// Equations of state of the paper (section II, eqs. (4), (7), (11); Appendix B), for local values.
// All in 2D: eta = (pi/4) sum_i rho_i sigma_i^2.

#include <cstddef>
#include <vector>

namespace vg::obs {

// Henderson's contact value for hard disks, chi = (1 - 7 eta/16) / (1 - eta)^2 (paper ref. [31]).
double henderson_chi(double eta);

// Eq. (7), one species: P = rho T [1 + (1 + alpha) eta chi]. Pass T_y for the yy component.
double pressure_eq7(double rho, double temperature, double alpha, double eta, double chi);

struct SpeciesState {
    double rho = 0.0;          // number density
    double temperature = 0.0;  // T_i (or T_i,y for the yy component)
    double mass = 1.0;
    double diameter = 1.0;
};

enum class ContactValue {
    One,             // chi_ij = 1: the second-virial truncation the paper uses in IV.A
    JenkinsMancini,  // chi_ij = 1/(1-eta) + (9/8) eta/(1-eta)^2 * sigma_i sigma_j/(sigma_i + sigma_j)
                     //          * <sigma>/<sigma^2>; equals Henderson's chi for equal sizes
};

double contact_value(ContactValue mode, const std::vector<SpeciesState>& s, std::size_t i, std::size_t j);

// Eq. (4) with d = 2 (equivalently (B8)):
//   P = sum_i rho_i T_i + rho eta 2 sum_ij x_i x_j m_j/(m_i+m_j) (1+alpha_ij) T_i sigma_ij^2/<sigma^2> chi_ij
// alpha is row-major ns x ns. Zero total density gives 0.
double pressure_eq4(const std::vector<SpeciesState>& s, const std::vector<double>& alpha, ContactValue mode);

// Eq. (11) exactly as printed (two species of one diameter sigma):
//   P = rho1 T1 + rho2 T2 + pi sigma^2 / (2 (m1+m2)) [ (1+a11) rho1^2 m2 T1
//       + (1+a12) rho1 rho2 (m1 T2 + m2 T1) + (1+a22) rho2^2 m1 T2 ].
// Note: its like-species terms differ from eq. (4) with chi = 1 unless m1 = m2 (eq. (4) gives
// (1+a11) rho1^2 T1 (m1+m2)/2 inside the bracket); see pressure_eq4(..., ContactValue::One).
double pressure_eq11(const SpeciesState& s1, const SpeciesState& s2, double a11, double a12, double a22);

// Sum of rho_i T_i.
double pressure_ideal(const std::vector<SpeciesState>& s);

}  // namespace vg::obs
