// Moments of the rescaled velocity distributions (paper III.D, Figs. 6, 7) against the field they
// are reported with. A run rescales by a running field (a short equilibration window, then the
// profile so far), but c = v / sqrt(T_i,s(y) / m_s) is defined by the local temperature of the whole
// averaging window: <c^2>, kurtosis and a2 must be those of the field in effect when the table is
// made, whatever field the samples came in under.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "engine/observables/velocity_pdfs.hpp"

using namespace vg;
using namespace vg::obs;

namespace {

constexpr double kLy = 10.0;
constexpr int kFieldBins = 10;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Disk {
    std::size_t s;
    double y, vx, vy, w;
};

VelocityPdfConfig two_species() {
    VelocityPdfConfig cfg;
    cfg.ly = kLy;
    // A heavy minority species and a light one, inertia I = q m sigma^2 / 4.
    cfg.species = {SpeciesInfo{"a", 4.0, 2.0, 0.5 * 4.0 * 4.0 / 4.0}, SpeciesInfo{"b", 1.0, 1.0, 0.5 / 4.0}};
    cfg.cx_slices = 5;
    cfg.cy_slices = 5;
    cfg.bins = 60;
    cfg.range = 6.0;
    return cfg;
}

// The true local temperatures: T varies with height and species, Ty != Tx, as near a wall.
TemperatureField true_field() {
    TemperatureField f = TemperatureField::uniform(kFieldBins, kLy, 2, 1.0, 1.0, 1.0);
    for (std::size_t s = 0; s < 2; ++s) {
        for (std::size_t b = 0; b < static_cast<std::size_t>(kFieldBins); ++b) {
            const double t = (0.4 + 0.1 * static_cast<double>(b)) * (s == 0 ? 1.5 : 1.0);
            f.tx[s * kFieldBins + b] = t;
            f.ty[s * kFieldBins + b] = 1.3 * t;
            f.tr[s * kFieldBins + b] = 0.6 * t;
        }
    }
    return f;
}

// Disks drawn from the local Maxwellian of `f`, species 'a' a fifth of them.
std::vector<Snapshot> draw(const VelocityPdfConfig& cfg, const TemperatureField& f, int snapshots, int n,
                           std::uint64_t seed, std::vector<Disk>& all) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> uy(0.0, kLy), u(0.0, 1.0);
    std::vector<Snapshot> out;
    for (int k = 0; k < snapshots; ++k) {
        Snapshot snap;
        snap.ly = kLy;
        for (int p = 0; p < n; ++p) {
            const std::size_t s = u(rng) < 0.2 ? 0 : 1;
            const double y = uy(rng);
            const std::size_t i = s * kFieldBins + static_cast<std::size_t>(f.bin_of(y));
            const double m = cfg.species[s].mass, inertia = cfg.species[s].inertia;
            const Disk d{s, y, g(rng) * std::sqrt(f.tx[i] / m), g(rng) * std::sqrt(f.ty[i] / m),
                         g(rng) * std::sqrt(f.tr[i] / inertia)};
            snap.position.push_back({0.0, d.y});
            snap.velocity.push_back({d.vx, d.vy});
            snap.omega.push_back(d.w);
            snap.species_of.push_back(static_cast<unsigned>(s));
            all.push_back(d);
        }
        out.push_back(std::move(snap));
    }
    return out;
}

// What the profile of the whole window reports: Ti,s = <m v_i^2>, Tr,s = <I w^2> pooled per slice.
TemperatureField measured_field(const VelocityPdfConfig& cfg, const std::vector<Disk>& disks) {
    TemperatureField f = TemperatureField::uniform(kFieldBins, kLy, 2, 0.0, 0.0, 0.0);
    std::vector<double> n(f.tx.size(), 0.0);
    for (const Disk& d : disks) {
        const std::size_t i = d.s * kFieldBins + static_cast<std::size_t>(f.bin_of(d.y));
        const double m = cfg.species[d.s].mass, inertia = cfg.species[d.s].inertia;
        n[i] += 1.0;
        f.tx[i] += m * d.vx * d.vx;
        f.ty[i] += m * d.vy * d.vy;
        f.tr[i] += inertia * d.w * d.w;
    }
    for (std::size_t i = 0; i < n.size(); ++i) {
        f.tx[i] = n[i] > 0.0 ? f.tx[i] / n[i] : kNaN;
        f.ty[i] = n[i] > 0.0 ? f.ty[i] / n[i] : kNaN;
        f.tr[i] = n[i] > 0.0 ? f.tr[i] / n[i] : kNaN;
    }
    return f;
}

struct Expected {
    double n = 0.0, c2 = 0.0, kurtosis = 0.0;
};

// <c^2> and <c^4> / <c^2>^2 of the disks `in` selects, rescaled by the field f, one by one.
Expected direct(const VelocityPdfConfig& cfg, const std::vector<Disk>& disks, const TemperatureField& f,
                char component, const std::function<bool(const Disk&)>& in) {
    double n = 0.0, c2 = 0.0, c4 = 0.0;
    for (const Disk& d : disks) {
        if (!in(d)) continue;
        const std::size_t i = d.s * kFieldBins + static_cast<std::size_t>(f.bin_of(d.y));
        const double m = cfg.species[d.s].mass, inertia = cfg.species[d.s].inertia;
        const double c = component == 'x'   ? d.vx / std::sqrt(f.tx[i] / m)
                         : component == 'y' ? d.vy / std::sqrt(f.ty[i] / m)
                                            : d.w / std::sqrt(f.tr[i] / inertia);
        n += 1.0;
        c2 += c * c;
        c4 += c * c * c * c;
    }
    return {n, c2 / n, (c4 / n) / ((c2 / n) * (c2 / n))};
}

bool bulk(const Disk& d) {
    return d.y >= 0.2 * kLy && d.y < 0.8 * kLy;
}
// Folded slice 0 of 5: y' = min(y, L - y) < 0.1 L.
bool bottom(const Disk& d) {
    return std::min(d.y, kLy - d.y) < 0.1 * kLy;
}

void expect_moments(const PdfTable& t, const std::string& column, const Expected& e) {
    SCOPED_TRACE(t.name + " " + column);
    EXPECT_NEAR(t.stat(column + ".c2").value, e.c2, 1e-12 * e.c2);
    EXPECT_NEAR(t.stat(column + ".kurtosis").value, e.kurtosis, 1e-12 * e.kurtosis);
    EXPECT_NEAR(t.stat(column + ".a2").value, e.kurtosis / 3.0 - 1.0, 1e-12 * e.kurtosis);
    EXPECT_EQ(t.stat(column + ".moment_samples").value, e.n);
}

}  // namespace

TEST(VelocityMoments, AreThoseOfTheFinalFieldWhateverFieldTheSamplesCameInUnder) {
    // As in a run: the first samples come in under a noisy field (a short window: one slice of
    // species 'a' four times too cold, one too hot, one never visited (NaN)), the rest under the
    // true field; the table is made with the field measured over all samples. With that field the
    // pooled <m v_y^2> / Ty,s of each slice is 1 by definition, so <c^2> = 1 to rounding in every
    // column, and kurtosis and a2 are those of the disks rescaled one by one by the final field.
    // (The old accumulator rescaled each sample once, with the running field: <c^2> came out ~2
    // in the bottom slice of species 'a'.)
    const VelocityPdfConfig cfg = two_species();
    VelocityPdfAccumulator acc(cfg);
    const TemperatureField truth = true_field();
    TemperatureField noisy = truth;
    noisy.ty[0] *= 0.25;
    noisy.tx[0] *= 0.25;
    noisy.ty[1] *= 3.0;
    noisy.tx[kFieldBins - 1] = kNaN;  // slice 9 folds onto slice 0 of the cx_slices
    noisy.ty[kFieldBins - 1] = kNaN;
    noisy.tx[5] *= 0.2;  // a bulk slice of 'a'
    noisy.tr[5] *= 0.2;

    std::vector<Disk> disks;
    acc.set_field(noisy);
    for (const Snapshot& s : draw(cfg, truth, 10, 2000, 11, disks)) acc.sample(s);
    const std::size_t first = disks.size();
    acc.set_field(truth);
    for (const Snapshot& s : draw(cfg, truth, 30, 2000, 12, disks)) acc.sample(s);
    const TemperatureField final_field = measured_field(cfg, disks);
    acc.set_field(final_field);

    const PdfTable cx = acc.cx(), cxs = acc.cx_slices(), cys = acc.cy_slices(), om = acc.omega();
    for (const PdfTable* t : {&cx, &cxs, &cys, &om}) {
        for (const Scalar& st : t->stats) {
            if (st.name.size() > 3 && st.name.substr(st.name.size() - 3) == ".c2") {
                EXPECT_NEAR(st.value, 1.0, 1e-12) << t->name << " " << st.name;
            }
        }
    }
    auto species = [](std::size_t s) { return [s](const Disk& d) { return d.s == s; }; };
    auto both = [](auto f, auto g) { return [f, g](const Disk& d) { return f(d) && g(d); }; };
    expect_moments(cx, "P_all", direct(cfg, disks, final_field, 'x', bulk));
    expect_moments(cx, "P_a", direct(cfg, disks, final_field, 'x', both(bulk, species(0))));
    expect_moments(cxs, "P_a_y0.000-0.100", direct(cfg, disks, final_field, 'x', both(bottom, species(0))));
    expect_moments(cys, "P_a_y0.000-0.100", direct(cfg, disks, final_field, 'y', both(bottom, species(0))));
    expect_moments(cys, "P_all_y0.000-0.100", direct(cfg, disks, final_field, 'y', bottom));
    expect_moments(om, "P_b", direct(cfg, disks, final_field, 'w', both(bulk, species(1))));

    // The histograms keep the field each sample came in under: samples of 'a' in the slice the
    // noisy field had no temperature for are missing from them, but not from the moments.
    std::size_t skipped = 0;
    for (std::size_t i = 0; i < first; ++i)
        if (disks[i].s == 0 && disks[i].y >= 0.9 * kLy) ++skipped;
    ASSERT_GT(skipped, 0u);
    const Expected bottom_a = direct(cfg, disks, final_field, 'y', both(bottom, species(0)));
    EXPECT_EQ(cys.stat("P_a_y0.000-0.100.samples").value, bottom_a.n - static_cast<double>(skipped));
}

TEST(VelocityMoments, OfGaussianVelocitiesUnderAWrongFieldAreGaussianWithTheRightOne) {
    // Local Maxwellian velocities binned under a uniform field 4x too cold: the moments reported
    // with the true field are those of the unit Gaussian, <c^2> = 1, kurtosis 3, a2 = 0 (tolerances
    // ~4 standard errors for the 1.2e4 bulk samples of 'a': sqrt(2/n) on <c^2>, sqrt(96/n) on the
    // kurtosis); the old code reported the field they were binned with, <c^2> = T / 0.1 = 4 to 20.
    const VelocityPdfConfig cfg = two_species();
    VelocityPdfAccumulator acc(cfg);
    const TemperatureField truth = true_field();
    acc.set_field(TemperatureField::uniform(kFieldBins, kLy, 2, 0.1, 0.1, 0.1));
    std::vector<Disk> disks;
    for (const Snapshot& s : draw(cfg, truth, 20, 5000, 21, disks)) acc.sample(s);
    acc.set_field(truth);
    const PdfTable cx = acc.cx();
    const PdfTable om = acc.omega();
    for (const char* col : {"P_all", "P_a", "P_b"}) {
        EXPECT_NEAR(cx.stat(std::string(col) + ".c2").value, 1.0, 0.06) << col;
        EXPECT_NEAR(cx.stat(std::string(col) + ".kurtosis").value, 3.0, 0.4) << col;
        EXPECT_NEAR(om.stat(std::string(col) + ".c2").value, 1.0, 0.06) << col;
    }
    EXPECT_NEAR(cx.stat("P_all.a2").value, 0.0, 0.05);
}

TEST(VelocityMoments, SurviveAChangeOfFieldSlicing) {
    // `vibrogas render` samples under the one-slice default field until the first profile, then a
    // field in the profile's slices. With temperatures that do not depend on height the earlier
    // samples are rescaled exactly (by the new field at their slice centre): <c^2> = <m v_x^2> / Tx.
    const VelocityPdfConfig cfg = two_species();
    VelocityPdfAccumulator acc(cfg);
    TemperatureField flat = TemperatureField::uniform(kFieldBins, kLy, 2, 0.7, 0.9, 0.5);
    std::vector<Disk> disks;
    // Under the default field (one slice, T = 1), then under the flat field in 10 slices.
    for (const Snapshot& s : draw(cfg, flat, 5, 2000, 31, disks)) acc.sample(s);
    acc.set_field(flat);
    for (const Snapshot& s : draw(cfg, flat, 5, 2000, 32, disks)) acc.sample(s);
    const PdfTable cx = acc.cx();
    expect_moments(cx, "P_all", direct(cfg, disks, flat, 'x', bulk));
    expect_moments(acc.cy_slices(), "P_b_y0.400-0.500", direct(cfg, disks, flat, 'y', [](const Disk& d) {
                       return d.s == 1 && std::min(d.y, kLy - d.y) >= 0.4 * kLy;
                   }));
}
