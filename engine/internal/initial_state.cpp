#include "engine/internal/initial_state.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "engine/internal/cell_grid.hpp"
#include "engine/world.hpp"

namespace vg {
namespace {

// Random sequential insertion in 2D jams at a coverage of about 0.547 (equal disks); well before
// that the number of tries explodes, so the budget is bounded and the error says what to do.
constexpr double kRsaJamming = 0.547;

struct Placer {
    const WorldDef& def;
    bool periodic_y;
    CellGrid grid;
    std::vector<Vec2> pos;
    std::vector<double> radius;

    bool fits(Vec2 r, double rad) const {
        std::uint32_t cells[9];
        const int k = grid.neighbourhood(grid.cell_at(r), cells);
        // A candidate may be larger than the cells' side_min when mixtures differ a lot, so the
        // search radius covers the largest pair distance; cells are >= the largest diameter.
        for (int c = 0; c < k; ++c)
            for (std::uint32_t j = grid.head(cells[c]); j != grid.end(); j = grid.next(j)) {
                const double dx = min_image(r.x - pos[j].x, def.lx);
                const double dy = periodic_y ? min_image(r.y - pos[j].y, def.ly) : r.y - pos[j].y;
                const double s = rad + radius[j];
                if (dx * dx + dy * dy < s * s * (1.0 + 1e-9)) return false;
            }
        return true;
    }
};

std::vector<std::uint32_t> species_list(const WorldDef& def) {
    std::vector<std::uint32_t> list;
    for (std::uint32_t s = 0; s < def.species.size(); ++s) list.insert(list.end(), def.species[s].count, s);
    return list;
}

constexpr std::uint64_t kTriesPerStopCheck = 4096;

void throw_if(const std::function<bool()>& stop) {
    if (stop()) throw Stopped("stopped while the disks were being placed");
}

void place_random(const WorldDef& def, Rng& rng, InitialState& out, double max_d,
                  const std::function<bool()>& stop) {
    const bool py = is_periodic_y(def);
    Placer pl{def, py, {}, {}, {}};
    const std::size_t n = def.n_total;
    // About one disk per cell (cells no smaller than a diameter): one-diameter cells in a dilute box
    // made the grid's memory grow with the box area, 3 GB for 100 disks at eta0 = 1e-7. The cell
    // size changes only the search, never which positions fit, so the start is the same.
    const double per_disk = std::sqrt(def.lx * def.ly / static_cast<double>(std::max<std::size_t>(n, 1)));
    pl.grid.build(def.lx, 0.0, def.ly, py, max_d, std::max(max_d, per_disk), n);
    const double lo = wall_reach(def.bottom), hi = def.ly - wall_reach(def.top);  // clear of sinusoidal walls
    pl.pos.reserve(n);
    pl.radius.reserve(n);
    // Largest disks first: they are the hard ones to fit.
    std::vector<std::uint32_t> order(def.species.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](auto a, auto b) { return def.species[a].diameter > def.species[b].diameter; });
    const std::uint64_t budget = 2000 * static_cast<std::uint64_t>(n) + 100000;
    std::uint64_t tries = 0;
    for (std::uint32_t s : order) {
        const double rad = 0.5 * def.species[s].diameter;
        for (std::size_t k = 0; k < def.species[s].count; ++k) {
            for (;;) {
                if (tries % kTriesPerStopCheck == 0) throw_if(stop);
                if (++tries > budget)
                    throw std::invalid_argument(
                        "eta0: random insertion placed only " + std::to_string(pl.pos.size()) + " of " +
                        std::to_string(n) + " disks at packing fraction " + std::to_string(def.eta0) +
                        " (random sequential insertion jams near " + std::to_string(kRsaJamming) +
                        " in 2D); lower eta0 or set initial.placement = \"lattice\"");
                const double x = rng.uniform() * def.lx;
                const double y =
                    py ? rng.uniform() * def.ly : lo + rad + rng.uniform() * (hi - lo - 2.0 * rad);
                if (!pl.fits({x, y}, rad)) continue;
                const auto id = static_cast<std::uint32_t>(pl.pos.size());
                pl.pos.push_back({x, y});
                pl.radius.push_back(rad);
                pl.grid.insert(id, pl.grid.cell_at({x, y}));
                out.species.push_back(s);
                break;
            }
        }
    }
    out.position = std::move(pl.pos);
}

void place_lattice(const WorldDef& def, Rng& rng, InitialState& out, double max_d) {
    const bool py = is_periodic_y(def);
    const std::size_t n = def.n_total;
    const double lo = wall_reach(def.bottom), hi = def.ly - wall_reach(def.top);
    const double usable_h = py ? def.ly : hi - lo - max_d;
    auto cols = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n) * def.lx / usable_h)));
    cols = std::max<std::size_t>(cols, 1);
    const std::size_t rows = (n + cols - 1) / cols;
    const double dx = def.lx / static_cast<double>(cols);
    const double dy = usable_h / static_cast<double>(rows);
    if (dx < max_d * (1.0 + 1e-9) || dy < max_d * (1.0 + 1e-9))
        throw std::invalid_argument("eta0: a square lattice of " + std::to_string(n) + " disks of diameter " +
                                    std::to_string(max_d) + " does not fit in the box (spacing " +
                                    std::to_string(std::min(dx, dy)) + "); lower eta0");
    const double y0 = py ? 0.5 * dy : lo + 0.5 * max_d + 0.5 * dy;
    std::vector<Vec2> sites;
    sites.reserve(rows * cols);
    for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t c = 0; c < cols; ++c)
            sites.push_back({(static_cast<double>(c) + 0.5) * dx, y0 + static_cast<double>(r) * dy});
    // Random choice of n sites (Fisher-Yates), so species are mixed and empty sites scattered.
    for (std::size_t k = sites.size(); k > 1; --k) {
        const std::size_t m = static_cast<std::size_t>(rng.next_u64() % k);
        std::swap(sites[k - 1], sites[m]);
    }
    sites.resize(n);
    out.position = std::move(sites);
    out.species = species_list(def);
}

void place_given(const WorldDef& def, InitialState& out, const std::function<bool()>& stop) {
    const GivenState& g = def.initial.given;
    const std::size_t n = def.n_total;
    auto bad = [](const std::string& m) { throw std::invalid_argument("initial.given: " + m); };
    if (g.position.size() != n)
        bad("has " + std::to_string(g.position.size()) + " positions for " + std::to_string(n) +
            " particles");
    if (!g.velocity.empty() && g.velocity.size() != n) bad("needs one velocity per particle or none");
    if (!g.omega.empty() && g.omega.size() != n) bad("needs one spin per particle or none");
    out.species = species_list(def);
    const bool py = is_periodic_y(def);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 r = g.position[i];
        const double rad = 0.5 * def.species[out.species[i]].diameter;
        if (!(r.x >= 0.0 && r.x < def.lx) ||
            !(py ? r.y >= 0.0 && r.y < def.ly
                 : r.y >= wall_reach(def.bottom) + rad && r.y <= def.ly - wall_reach(def.top) - rad))
            bad("particle " + std::to_string(i) + " at (" + std::to_string(r.x) + ", " + std::to_string(r.y) +
                ") is outside the box");
        // O(N^2): explicit starts are small (tests, hand-made set-ups).
        if (i % 256 == 0) throw_if(stop);
        for (std::size_t j = 0; j < i; ++j) {
            const double dx = min_image(r.x - g.position[j].x, def.lx);
            const double dy = py ? min_image(r.y - g.position[j].y, def.ly) : r.y - g.position[j].y;
            const double s2 = rad + 0.5 * def.species[out.species[j]].diameter;
            if (dx * dx + dy * dy < s2 * s2)
                bad("particles " + std::to_string(j) + " and " + std::to_string(i) + " overlap");
        }
    }
    out.position = g.position;
}

}  // namespace

InitialState make_initial_state(const WorldDef& def, Rng& rng, const std::function<bool()>& stop) {
    InitialState out;
    double max_d = 0.0;
    for (const auto& s : def.species) max_d = std::max(max_d, s.diameter);
    if (def.initial.placement == Placement::Lattice)
        place_lattice(def, rng, out, max_d);
    else if (def.initial.placement == Placement::Given)
        place_given(def, out, stop);
    else
        place_random(def, rng, out, max_d, stop);

    const std::size_t n = out.position.size();
    bool rough = false;
    for (double a : def.alpha_t) rough = rough || a != -1.0;
    out.velocity.resize(n);
    out.omega.assign(n, 0.0);
    const double t0 = def.initial.temperature;
    Vec2 p{};
    double mass = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& s = def.species[out.species[i]];
        const double sd = std::sqrt(t0 / s.mass);
        if (def.initial.velocities == VelocityStart::FixedSpeed) {
            const double phi = 2.0 * std::numbers::pi * rng.uniform();
            out.velocity[i] = {std::cos(phi), std::sin(phi)};
        } else {
            out.velocity[i] = {sd * rng.normal(), sd * rng.normal()};
        }
        p += s.mass * out.velocity[i];
        mass += s.mass;
        if (rough)
            out.omega[i] =
                std::sqrt(t0 / (s.inertia_factor * s.mass * s.diameter * s.diameter / 4.0)) * rng.normal();
    }
    // An explicit start keeps what it lists (its velocities as given, not re-centred or rescaled).
    const GivenState& given = def.initial.given;
    if (def.initial.placement == Placement::Given) {
        if (!given.omega.empty()) out.omega = given.omega;
        if (!given.velocity.empty()) {
            out.velocity = given.velocity;
            return out;
        }
    }
    if (n > 1) {
        // Zero total momentum, then rescale so the kinetic temperature is exactly t0.
        const Vec2 vcm = (1.0 / mass) * p;
        double ke2 = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            out.velocity[i] -= vcm;
            ke2 += def.species[out.species[i]].mass * norm2(out.velocity[i]);
        }
        const double scale = std::sqrt(2.0 * t0 * static_cast<double>(n) / ke2);
        for (auto& v : out.velocity) v *= scale;
    }
    return out;
}

}  // namespace vg
