#pragma once
// Effective restitution coefficients of pair collisions (paper III.E, Figs. 8-10).
//
//   alpha_1d = - v'_12,x / v_12,x     (eq. (9))
//   beta     = |v'_12| / |v_12|       (eq. (10))
// with v_12 = v_1 - v_2 before and v'_12 after the collision. Reading of eq. (9): the paper prints
// alpha_1d = v'_12,x / v_12,x without a minus sign, but then a head-on collision would give
// -alpha and "alpha_1d > 1" could not mean "the projected collision gained energy"; with the minus
// sign a head-on collision gives alpha_1d = alpha, as in the RRC model and Feitosa & Menon. Collisions
// with v_12,x = 0 are skipped for alpha_1d.
//
// Conditional PDF mu(alpha_1d | g_x): g = v_12 / sqrt(2 T) with T the total local temperature at the
// height of the collision ((y_1 + y_2) / 2, from a TemperatureField); a collision belongs to window k
// when | |g_x| - g_k | <= halfwidth * g_k.
// Tail: mu(alpha_1d) for alpha_1d > 1 on log-spaced bins, fitted to C alpha_1d^p by weighted least
// squares on log mu (weights = counts, the Poisson variance of log mu being 1/count); the paper
// finds p = -2.

#include <cstdint>
#include <vector>

#include "engine/event_observer.hpp"
#include "engine/observables/histogram.hpp"
#include "engine/observables/pdf_table.hpp"
#include "engine/observables/velocity_pdfs.hpp"

namespace vg::obs {

struct PowerLawFit {
    double exponent = 0.0;
    double exponent_error = 0.0;
    double prefactor = 0.0;
    int points = 0;        // bins used (non-empty)
    double samples = 0.0;  // counts in the fitted bins
};

// Fits density = C x^p over the non-empty bins of a log-scale histogram (Eigen least squares).
PowerLawFit fit_power_law(const Histogram& log_histogram);

struct RestitutionConfig {
    std::pair<double, double> alpha1d_range{-10.0, 10.0};
    int alpha1d_bins = 400;
    std::pair<double, double> tail_range{2.0, 50.0};
    int tail_bins = 16;
    std::pair<double, double> beta_range{0.0, 3.0};
    int beta_bins = 300;
    std::vector<double> gx{0.2, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0};
    double gx_halfwidth = 0.1;
};

class RestitutionAccumulator : public EventObserver {
  public:
    explicit RestitutionAccumulator(const RestitutionConfig& config);

    void set_field(const TemperatureField& field) { field_ = field; }
    void on_collision(const CollisionRecord& c) override;
    void clear();

    std::uint64_t collisions() const { return collisions_; }
    // Fraction of collisions (with v_12,x != 0) having alpha_1d > 1.
    double fraction_above_one() const;
    PowerLawFit tail_fit() const { return fit_power_law(tail_); }

    PdfTable alpha1d() const;           // mu(alpha_1d), stats include the tail fit
    PdfTable alpha1d_tail() const;      // log bins for alpha_1d > tail_range.first, with the fitted law
    PdfTable alpha1d_given_gx() const;  // one column per g_x window
    PdfTable beta() const;
    // The accumulated values as bytes (checkpoints, engine/state_bytes.hpp). load() reads them into
    // one made with the same configuration, and throws StateError if the layout differs.
    void save(ByteWriter& out) const;
    void load(ByteReader& in);

  private:
    RestitutionConfig config_;
    TemperatureField field_;
    Histogram alpha1d_, tail_, beta_;
    std::vector<Histogram> conditional_;
    std::uint64_t collisions_ = 0, counted_ = 0, above_one_ = 0;
    Moments beta_moments_;
};

}  // namespace vg::obs
