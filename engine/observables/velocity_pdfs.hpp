#pragma once
// Rescaled velocity distributions (paper III.D, IV.C; Figs. 6, 7, 17).
//
// Each velocity is rescaled by the LOCAL temperature of its species at its height:
//   c_x = v_x / sqrt(T_x,s(y) / m_s),  c_y = v_y / sqrt(T_y,s(y) / m_s),  c_w = w / sqrt(T_r,s(y) / I_s)
// (the paper writes c_x = v_x / sqrt(T_x) with m = 1). The local temperatures come from a
// TemperatureField, in practice the profile measured so far (the run refreshes it at every block
// end, starting from the profile of the last steady-state window), so <c^2> is 1 up to the drift of
// the field; the tables report <c^2> so a reader can check.
//   cx:        P(c_x) over the bulk (default 0.2 L - 0.8 L), per species and all together
//   cx_slices: P(c_x) in height slices of the lower half cell, y folded by the up-down symmetry
//              (y -> min(y, L - y)), slice k covering [k, k+1) * (L/2) / n_slices
//   cy_slices: P(c_y) in the same kind of slices (Fig. 6)
//   omega:     P(c_w) over the bulk, per species
// Every table carries the unit Gaussian as a reference column and <c^2>, kurtosis and the Sonine a2
// of every distribution.

#include <cstddef>
#include <string>
#include <vector>

#include "engine/observables/histogram.hpp"
#include "engine/observables/pdf_table.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/snapshot.hpp"

namespace vg::obs {

// Local temperatures per species and slice (index s * bins + b), plus the total T per slice.
struct TemperatureField {
    int bins = 1;
    double ly = 1.0;
    std::size_t species = 1;
    std::vector<double> tx, ty, tr;   // per species and slice
    std::vector<double> t_total;      // per slice, (Tx + Ty) / 2 of all particles

    int bin_of(double y) const;
    // Uniform field (tests, or before anything is measured).
    static TemperatureField uniform(int bins, double ly, std::size_t species, double tx, double ty, double tr);
};

// From the columns Tx_<s>, Ty_<s>, Tr_<s> and T of a profile table.
TemperatureField temperature_field(const Profiles& profiles);

struct VelocityPdfConfig {
    double ly = 1.0;
    std::vector<SpeciesInfo> species;
    std::pair<double, double> bulk{0.2, 0.8};  // units of ly
    int cx_slices = 5;
    int cy_slices = 5;
    int bins = 200;
    double range = 6.0;                        // histograms over [-range, range]
};

class VelocityPdfAccumulator {
public:
    explicit VelocityPdfAccumulator(const VelocityPdfConfig& config);

    void set_field(const TemperatureField& field) { field_ = field; }
    const TemperatureField& field() const { return field_; }
    void sample(const Snapshot& snapshot);
    void clear();

    PdfTable cx() const;
    PdfTable cx_slices() const;
    PdfTable cy_slices() const;
    PdfTable omega() const;

private:
    struct Dist {
        Histogram h;
        Moments m;
        void add(double c) {
            h.add(c);
            m.add(c);
        }
    };
    Dist make() const;
    PdfTable table(const std::string& name, const std::string& x_name, const std::string& description,
                   const std::vector<std::pair<std::string, const Dist*>>& dists) const;
    // All species together ("P_all"), then each species when there are several.
    PdfTable bulk_table(const std::string& name, const std::string& x_name, const std::string& description,
                        const std::vector<Dist>& dists) const;
    // Per species (when several) and all, one column per height slice.
    PdfTable slice_table(const std::string& name, const std::string& x_name, const std::string& description,
                         const std::vector<Dist>& dists, int slices) const;
    std::string label(std::size_t s) const;

    VelocityPdfConfig config_;
    TemperatureField field_;
    std::size_t ns_;
    std::vector<Dist> cx_;            // per species, then all species at index ns
    std::vector<Dist> omega_;         // per species, then all
    std::vector<Dist> cx_slice_;      // (ns + 1) * slices
    std::vector<Dist> cy_slice_;
};

}  // namespace vg::obs
