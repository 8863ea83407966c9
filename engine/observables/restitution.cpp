#include "engine/observables/restitution.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace vg::obs {

PowerLawFit fit_power_law(const Histogram& h) {
    // Weighted linear least squares of log(density) = log C + p log x.
    std::vector<double> lx, ly, w;
    PowerLawFit fit;
    for (std::size_t k = 0; k < h.size(); ++k) {
        if (h.count(k) <= 0.0) continue;
        lx.push_back(std::log(h.center(k)));
        ly.push_back(std::log(h.density(k)));
        w.push_back(h.count(k));
        fit.samples += h.count(k);
    }
    fit.points = static_cast<int>(lx.size());
    if (fit.points < 2) {
        fit.exponent = fit.exponent_error = fit.prefactor = std::numeric_limits<double>::quiet_NaN();
        return fit;
    }
    const auto n = static_cast<Eigen::Index>(lx.size());
    Eigen::MatrixXd a(n, 2);
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double sw = std::sqrt(w[static_cast<std::size_t>(i)]);
        a(i, 0) = sw;
        a(i, 1) = sw * lx[static_cast<std::size_t>(i)];
        b(i) = sw * ly[static_cast<std::size_t>(i)];
    }
    const Eigen::Matrix2d ata = a.transpose() * a;
    const Eigen::Vector2d sol = ata.ldlt().solve(a.transpose() * b);
    fit.prefactor = std::exp(sol(0));
    fit.exponent = sol(1);
    // Errors from the inverse normal matrix (weights are inverse variances), scaled by the reduced
    // chi^2 when it exceeds one (binning and finite-range effects).
    const Eigen::Matrix2d cov = ata.inverse();
    const double chi2 = (a * sol - b).squaredNorm();
    const double dof = static_cast<double>(n - 2);
    const double scale = dof > 0.0 ? std::max(1.0, chi2 / dof) : 1.0;
    fit.exponent_error = std::sqrt(cov(1, 1) * scale);
    return fit;
}

RestitutionAccumulator::RestitutionAccumulator(const RestitutionConfig& config)
    : config_(config),
      field_(TemperatureField::uniform(1, 1.0, 1, 1.0, 1.0, 1.0)),
      alpha1d_(config.alpha1d_range.first, config.alpha1d_range.second,
               static_cast<std::size_t>(config.alpha1d_bins)),
      tail_(config.tail_range.first, config.tail_range.second, static_cast<std::size_t>(config.tail_bins),
            Histogram::Scale::Log),
      beta_(config.beta_range.first, config.beta_range.second, static_cast<std::size_t>(config.beta_bins)) {
    clear();
}

void RestitutionAccumulator::save(ByteWriter& out) const {
    out.tag("REST");
    field_.save(out);
    alpha1d_.save(out);
    tail_.save(out);
    beta_.save(out);
    out.put<std::uint64_t>(conditional_.size());
    for (const Histogram& h : conditional_) h.save(out);
    out.put(collisions_);
    out.put(counted_);
    out.put(above_one_);
    beta_moments_.save(out);
}

void RestitutionAccumulator::load(ByteReader& in) {
    in.expect_tag("REST");
    clear();
    field_.load(in);
    alpha1d_.load(in);
    tail_.load(in);
    beta_.load(in);
    if (in.count(8, "restitution windows") != conditional_.size())
        throw StateError("restitution: another number of g_x windows");
    for (Histogram& h : conditional_) h.load(in);
    collisions_ = in.get<std::uint64_t>("restitution counts");
    counted_ = in.get<std::uint64_t>("restitution counts");
    above_one_ = in.get<std::uint64_t>("restitution counts");
    beta_moments_.load(in);
}

void RestitutionAccumulator::clear() {
    alpha1d_.clear();
    tail_.clear();
    beta_.clear();
    conditional_.assign(config_.gx.size(), alpha1d_);
    collisions_ = counted_ = above_one_ = 0;
    beta_moments_ = Moments{};
}

void RestitutionAccumulator::on_collision(const CollisionRecord& c) {
    ++collisions_;
    const Vec2 g = c.v_i_pre - c.v_j_pre;
    const Vec2 gp = c.v_i_post - c.v_j_post;
    const double g2 = norm2(g);
    if (g2 > 0.0) {
        const double b = std::sqrt(norm2(gp) / g2);
        beta_.add(b);
        beta_moments_.add(b);
    }
    if (g.x == 0.0) return;
    const double a = -gp.x / g.x;
    ++counted_;
    if (a > 1.0) ++above_one_;
    alpha1d_.add(a);
    tail_.add(a);
    const double t = field_.t_total[static_cast<std::size_t>(field_.bin_of(0.5 * (c.r_i.y + c.r_j.y)))];
    if (!(t > 0.0)) return;
    const double gx = std::abs(g.x) / std::sqrt(2.0 * t);
    for (std::size_t k = 0; k < config_.gx.size(); ++k) {
        if (std::abs(gx - config_.gx[k]) <= config_.gx_halfwidth * config_.gx[k]) conditional_[k].add(a);
    }
}

double RestitutionAccumulator::fraction_above_one() const {
    return counted_ > 0 ? static_cast<double>(above_one_) / static_cast<double>(counted_)
                        : std::numeric_limits<double>::quiet_NaN();
}

PdfTable RestitutionAccumulator::alpha1d() const {
    PdfTable t = pdf_axis(
        "alpha1d", "alpha_1d",
        "mu(alpha_1d), alpha_1d = -v'_12,x / v_12,x (eq. 9 with the sign making head-on = alpha)", alpha1d_);
    t.columns.push_back(density_column("mu", alpha1d_));
    const PowerLawFit f = tail_fit();
    t.stats.push_back({"collisions", static_cast<double>(collisions_), 0.0});
    t.stats.push_back({"fraction_above_1", fraction_above_one(), 0.0});
    t.stats.push_back({"tail_exponent", f.exponent, f.exponent_error});
    t.stats.push_back({"tail_points", static_cast<double>(f.points), 0.0});
    return t;
}

PdfTable RestitutionAccumulator::alpha1d_tail() const {
    PdfTable t = pdf_axis("alpha1d_tail", "alpha_1d",
                          "mu(alpha_1d) on log bins for the tail, with the fit C alpha_1d^p", tail_);
    // Densities normalised over all collisions, like mu(alpha_1d).
    t.columns.push_back(density_column("mu", tail_));
    const PowerLawFit f = tail_fit();
    t.columns.push_back(
        curve_column("fit", t.x, [&](double x) { return f.prefactor * std::pow(x, f.exponent); }));
    t.stats.push_back({"tail_exponent", f.exponent, f.exponent_error});
    t.stats.push_back({"tail_prefactor", f.prefactor, 0.0});
    t.stats.push_back({"tail_samples", f.samples, 0.0});
    return t;
}

PdfTable RestitutionAccumulator::alpha1d_given_gx() const {
    PdfTable t =
        pdf_axis("alpha1d_given_gx", "alpha_1d",
                 "mu(alpha_1d | g_x), g = v_12 / sqrt(2 T(y)) with local total T; window |g_x| within "
                 "(1 +- halfwidth) g_k; each column normalised over its window",
                 alpha1d_);
    for (std::size_t k = 0; k < config_.gx.size(); ++k) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "mu_gx%g", config_.gx[k]);
        t.columns.push_back(density_column(buf, conditional_[k]));
        t.stats.push_back({std::string(buf) + ".samples", conditional_[k].total(), 0.0});
    }
    t.stats.push_back({"gx_halfwidth", config_.gx_halfwidth, 0.0});
    return t;
}

PdfTable RestitutionAccumulator::beta() const {
    PdfTable t = pdf_axis("beta", "beta", "rho(beta), beta = |v'_12| / |v_12| (eq. 10)", beta_);
    t.columns.push_back(density_column("rho", beta_));
    t.stats.push_back({"mean", beta_moments_.mean(), 0.0});
    double above = 0.0;
    for (std::size_t k = 0; k < beta_.size(); ++k)
        if (beta_.edge(k) >= 1.0) above += beta_.count(k);
    above += beta_.overflow();
    t.stats.push_back({"fraction_above_1",
                       beta_.total() > 0.0 ? above / beta_.total() : std::numeric_limits<double>::quiet_NaN(),
                       0.0});
    return t;
}

}  // namespace vg::obs
