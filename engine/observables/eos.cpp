#include "engine/observables/eos.hpp"

#include <numbers>

namespace vg::obs {

double henderson_chi(double eta) {
    return (1.0 - 7.0 * eta / 16.0) / ((1.0 - eta) * (1.0 - eta));
}

double pressure_eq7(double rho, double temperature, double alpha, double eta, double chi) {
    return rho * temperature * (1.0 + (1.0 + alpha) * eta * chi);
}

namespace {
double packing(const std::vector<SpeciesState>& s) {
    double eta = 0.0;
    for (const auto& x : s) eta += std::numbers::pi / 4.0 * x.rho * x.diameter * x.diameter;
    return eta;
}
}  // namespace

double contact_value(ContactValue mode, const std::vector<SpeciesState>& s, std::size_t i, std::size_t j) {
    if (mode == ContactValue::One) return 1.0;
    const double eta = packing(s);
    double m1 = 0.0, m2 = 0.0;  // sum rho sigma, sum rho sigma^2
    for (const auto& x : s) {
        m1 += x.rho * x.diameter;
        m2 += x.rho * x.diameter * x.diameter;
    }
    const double si = s[i].diameter, sj = s[j].diameter;
    const double ratio = m2 > 0.0 ? m1 / m2 : 1.0 / si;
    return 1.0 / (1.0 - eta) + 9.0 / 8.0 * eta / ((1.0 - eta) * (1.0 - eta)) * si * sj / (si + sj) * ratio;
}

double pressure_ideal(const std::vector<SpeciesState>& s) {
    double p = 0.0;
    for (const auto& x : s) p += x.rho * x.temperature;
    return p;
}

double pressure_eq4(const std::vector<SpeciesState>& s, const std::vector<double>& alpha, ContactValue mode) {
    const std::size_t ns = s.size();
    double rho = 0.0, sig2 = 0.0;
    for (const auto& x : s) {
        rho += x.rho;
        sig2 += x.rho * x.diameter * x.diameter;
    }
    if (rho <= 0.0) return 0.0;
    sig2 /= rho;  // <sigma^2> over number fractions
    const double eta = packing(s);
    double ex = 0.0;
    for (std::size_t i = 0; i < ns; ++i) {
        for (std::size_t j = 0; j < ns; ++j) {
            const double xi = s[i].rho / rho, xj = s[j].rho / rho;
            const double sij = 0.5 * (s[i].diameter + s[j].diameter);
            ex += xi * xj * s[j].mass / (s[i].mass + s[j].mass) * (1.0 + alpha[i * ns + j]) *
                  s[i].temperature * sij * sij / sig2 * contact_value(mode, s, i, j);
        }
    }
    return pressure_ideal(s) + rho * eta * 2.0 * ex;
}

double pressure_eq11(const SpeciesState& s1, const SpeciesState& s2, double a11, double a12, double a22) {
    const double sigma = s1.diameter;
    const double m1 = s1.mass, m2 = s2.mass;
    const double bracket = (1.0 + a11) * s1.rho * s1.rho * m2 * s1.temperature +
                           (1.0 + a12) * s1.rho * s2.rho * (m1 * s2.temperature + m2 * s1.temperature) +
                           (1.0 + a22) * s2.rho * s2.rho * m1 * s2.temperature;
    return s1.rho * s1.temperature + s2.rho * s2.temperature +
           std::numbers::pi * sigma * sigma / (2.0 * (m1 + m2)) * bracket;
}

}  // namespace vg::obs
