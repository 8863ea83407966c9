#include "tests/support/render_fixture.hpp"

#include <cmath>
#include <cstdint>

namespace vg::testing {

using namespace vg::render;  // the renderer's types, in this file of its fixtures

namespace {

// splitmix64: a fixed, portable stream of numbers for the test states.
struct Stream {
    std::uint64_t x;
    std::uint64_t next() {
        std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    double normal() {
        const double u = uniform() + 1e-12, v = uniform();
        return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
    }
};

}  // namespace

std::unique_ptr<GlContext> try_context(std::string& why, GlBackend backend) {
    try {
        auto context = create_context(backend);
        activate(*context);
        return context;
    } catch (const RenderUnavailable& e) {
        why = std::string("no offscreen renderer: ") + e.what();
    } catch (const std::exception& e) {
        why = std::string("renderer failed to start: ") + e.what();
    }
    return nullptr;
}

Snapshot fixed_state() {
    Snapshot s;
    s.time = 12.5;
    s.lx = 40.0;
    s.ly = 24.0;
    s.bottom = WallKind::Sawtooth;
    s.top = WallKind::Thermal;
    s.species = {SpeciesInfo{"small", 1.0, 1.0, 0.125}, SpeciesInfo{"big", 2.5, 1.6, 0.8}};
    s.counters.collisions = 123456;
    Stream rng{42};
    for (int row = 0; row < 10; ++row) {
        for (int col = 0; col < 15; ++col) {
            const std::uint32_t sp = (row * 15 + col) % 4 == 0 ? 1 : 0;
            // Lattice spacing 2.4 leaves room for jitter without overlap; the row shift puts disks
            // across x = 0 / x = lx; row 0 touches the bottom wall, row 9 the top one.
            double x = 1.3 + col * 2.64 + (row % 2) * 1.32 + 0.3 * (rng.uniform() - 0.5);
            if (col == 0 && row % 4 == 0) x = 0.2;  // across x = 0: its image shows at x = lx
            x = std::fmod(x + s.lx, s.lx);
            const double r = sp == 1 ? 0.8 : 0.5;
            double y = 1.2 + row * 2.4 + 0.3 * (rng.uniform() - 0.5);
            if (row == 0) y = r;
            if (row == 9) y = s.ly - r;
            s.position.push_back({x, y});
            // Hotter near the bottom (the vibrating wall), like a driven gas.
            const double scale = 1.6 - 0.05 * y;
            s.velocity.push_back({scale * rng.normal(), scale * rng.normal()});
            s.omega.push_back(1.5 * rng.normal());
            s.species_of.push_back(sp);
        }
    }
    return s;
}

Snapshot dense_state(std::size_t n, double eta) {
    Snapshot s;
    s.species = {SpeciesInfo{"1", 1.0, 1.0, 0.125}};
    const double area = static_cast<double>(n) * 0.7853981633974483 / eta;
    s.lx = std::sqrt(area * 16.0 / 9.0);
    s.ly = area / s.lx;
    s.bottom = WallKind::Sawtooth;
    s.top = WallKind::Sawtooth;
    Stream rng{7};
    s.position.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        s.position.push_back({rng.uniform() * s.lx, 0.5 + rng.uniform() * (s.ly - 1.0)});
        s.velocity.push_back({rng.normal(), rng.normal()});
        s.omega.push_back(0.0);
        s.species_of.push_back(0);
    }
    return s;
}

PlotPanels fixed_panels(double ly) {
    PlotPanels p;
    Series eta{"eta/eta0", {}, {}, 0, true, true, false, {}};
    Series t{"T", {}, {}, 0, true, false, false, {}}, tx{"Tx", {}, {}, 0, true, false, false, {}},
        ty{"Ty", {}, {}, 0, true, false, false, {}};
    Series a{"A", {}, {}, 0, true, true, false, {}};
    for (int k = 0; k < 24; ++k) {
        const double y = (k + 0.5) * ly / 24.0;
        eta.x.push_back(0.4 + 1.8 * std::exp(-std::pow((y - 0.35 * ly) / (0.25 * ly), 2)));
        eta.y.push_back(y);
        const double temp = 1.0 / (1.0 + 0.08 * y);
        t.x.push_back(temp);
        tx.x.push_back(temp * (0.9 + 0.004 * y));
        ty.x.push_back(temp * (1.1 - 0.004 * y));
        a.x.push_back(0.1 - 0.008 * y);
        for (Series* s : {&t, &tx, &ty, &a}) s->y.push_back(y);
    }
    p.profiles.push_back(
        {"", {"eta/eta0", AxisScale::Linear, 0.0, {}}, {"y", AxisScale::Linear, {}, {}}, {eta}});
    p.profiles.push_back(
        {"", {"T, Tx, Ty", AxisScale::Linear, 0.0, {}}, {"y", AxisScale::Linear, {}, {}}, {t, tx, ty}});
    p.profiles.push_back({"", {"A", AxisScale::Linear, {}, {}}, {"y", AxisScale::Linear, {}, {}}, {a}});

    Series pdf{"P(c_x)", {}, {}, 0, false, true, false, {}};
    Series gauss{"Gaussian", {}, {}, 0x555555, true, false, true, {}, {}, true};
    for (int k = -20; k <= 20; ++k) {
        const double c = 0.2 * k;
        gauss.x.push_back(c);
        gauss.y.push_back(std::exp(-c * c) / 1.7724538509055159);
        pdf.x.push_back(c);
        pdf.y.push_back(std::exp(-std::pow(std::fabs(c), 1.5)) / 1.8);
    }
    p.others.push_back(
        {"velocity pdf", {"c_x", AxisScale::Linear, {}, {}}, {"P", AxisScale::Log, 1e-4, 1.0}, {pdf, gauss}});
    Series mu{"mu(alpha_1d)", {}, {}, 0, true, true, false, {}};
    for (int k = 0; k <= 10; ++k) {
        mu.x.push_back(0.1 * k);
        mu.y.push_back(0.3 + 0.5 * 0.1 * k * 0.1 * k);
    }
    p.others.push_back(
        {"", {"alpha_1d", AxisScale::Linear, 0.0, 1.0}, {"mu", AxisScale::Linear, {}, {}}, {mu}});
    return p;
}

obs::PdfTable fixed_cx_table() {
    obs::PdfTable t;
    t.x_name = "c_x";
    obs::Column pdf{"P_all", {}, {}}, gauss{"gaussian", {}, {}};
    for (int k = -40; k <= 40; ++k) {
        const double c = 0.125 * k;
        t.x.push_back(c);
        pdf.value.push_back(std::exp(-std::pow(std::fabs(c), 1.5)) / 1.8);
        gauss.value.push_back(std::exp(-0.5 * c * c) / 2.5066);
    }
    t.columns = {pdf, gauss};
    return t;
}

obs::PdfTable fixed_alpha1d_table() {
    obs::PdfTable t;
    t.x_name = "alpha_1d";
    obs::Column mu{"mu", {}, {}};
    for (int k = 0; k < 400; ++k) {  // alpha1d_range -10..10, bins of 0.05
        const double a = -10 + 0.05 * (k + 0.5);
        t.x.push_back(a);
        mu.value.push_back(a > 1 ? 0.6 / (a * a) : 0.6 * std::exp(-2 * (a - 0.9) * (a - 0.9)));
    }
    t.columns = {mu};
    return t;
}

}  // namespace vg::testing
