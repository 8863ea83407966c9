#include "engine/world_def.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "engine/species_label.hpp"

namespace vg {
namespace {

// Densest packing of equal disks (hexagonal); no box can hold more.
constexpr double kClosePacking = std::numbers::pi / (2.0 * std::numbers::sqrt3);

std::string fmt(double x) {
    std::ostringstream os;
    os << x;
    return os.str();
}

std::string species_key(std::size_t i, const char* field) {
    return "species[" + std::to_string(i) + "]." + field;
}

std::optional<DefinitionError> check_matrix(const std::vector<double>& m, std::size_t ns, const char* name,
                                            double lo, double hi) {
    if (m.empty()) return std::nullopt;
    if (m.size() != ns * ns)
        return DefinitionError{name, std::string(name) + " must be an " + std::to_string(ns) + "x" +
                                         std::to_string(ns) + " matrix (one row per species), got " +
                                         std::to_string(m.size()) + " entries"};
    for (std::size_t i = 0; i < ns; ++i)
        for (std::size_t j = 0; j < ns; ++j) {
            const double v = m[i * ns + j];
            if (!(v >= lo && v <= hi))
                return DefinitionError{name, std::string(name) + "[" + std::to_string(i) + "][" +
                                                 std::to_string(j) + "] = " + fmt(v) + " is outside [" +
                                                 fmt(lo) + ", " + fmt(hi) + "]"};
            if (m[i * ns + j] != m[j * ns + i])
                return DefinitionError{name, std::string(name) +
                                                 " must be symmetric (momentum conservation): [" +
                                                 std::to_string(i) + "][" + std::to_string(j) + "] != [" +
                                                 std::to_string(j) + "][" + std::to_string(i) + "]"};
        }
    return std::nullopt;
}

// Every field of a wall is checked, whatever its kind: a run file's values are all valid, so a live
// change of kind (the explorer) never meets a bad one. The kind then asks for more.
bool wall_ok(const WallDef& w, const char* side, std::optional<DefinitionError>& err) {
    const std::string key = side;
    auto bad = [&](const char* field, std::string message) {
        err = DefinitionError{key + "." + field, std::move(message)};
        return false;
    };
    if (!(w.velocity > 0.0 && std::isfinite(w.velocity)))
        return bad("velocity", "wall velocity v0 must be > 0, got " + fmt(w.velocity));
    if (!(w.temperature > 0.0 && std::isfinite(w.temperature)))
        return bad("temperature", "wall temperature T0 must be > 0, got " + fmt(w.temperature));
    if (!(w.amplitude >= 0.0 && std::isfinite(w.amplitude)))
        return bad("amplitude", "wall amplitude A must be >= 0, got " + fmt(w.amplitude));
    if (!(w.frequency >= 0.0 && std::isfinite(w.frequency)))
        return bad("frequency", "wall frequency f must be >= 0, got " + fmt(w.frequency));
    if (!std::isfinite(w.phase)) return bad("phase", "wall phase must be finite");
    if (w.kind == WallKind::Sinusoidal) {
        if (!(w.amplitude > 0.0))
            return bad("amplitude", "sinusoidal wall amplitude A must be > 0, got " + fmt(w.amplitude));
        if (!(w.frequency > 0.0))
            return bad("frequency", "sinusoidal wall frequency f must be > 0, got " + fmt(w.frequency));
    }
    return true;
}

// Total area of the disks of a definition whose counts are resolved.
double disk_area(const WorldDef& r) {
    double area = 0.0;
    for (const auto& s : r.species)
        area += static_cast<double>(s.count) * std::numbers::pi * s.diameter * s.diameter / 4.0;
    return area;
}

std::vector<std::size_t> resolve_counts(const WorldDef& def) {
    std::vector<std::size_t> counts(def.species.size(), 0);
    bool by_fraction = false;
    for (std::size_t i = 0; i < def.species.size(); ++i) {
        counts[i] = def.species[i].count;
        if (def.species[i].count == 0) by_fraction = true;
    }
    if (!by_fraction) return counts;
    // Largest-remainder rounding of n_total * fraction over the species given by fraction.
    std::size_t fixed = 0;
    double fsum = 0.0;
    for (std::size_t i = 0; i < def.species.size(); ++i) {
        if (def.species[i].count)
            fixed += def.species[i].count;
        else
            fsum += def.species[i].fraction;
    }
    const std::size_t rest = def.n_total > fixed ? def.n_total - fixed : 0;
    std::vector<std::pair<double, std::size_t>> remainders;
    std::size_t assigned = 0;
    for (std::size_t i = 0; i < def.species.size(); ++i) {
        if (def.species[i].count) continue;
        const double exact = fsum > 0.0 ? static_cast<double>(rest) * def.species[i].fraction / fsum : 0.0;
        counts[i] = static_cast<std::size_t>(std::floor(exact));
        assigned += counts[i];
        remainders.emplace_back(exact - std::floor(exact), i);
    }
    std::stable_sort(remainders.begin(), remainders.end(), [](auto a, auto b) { return a.first > b.first; });
    for (std::size_t k = 0; assigned < rest && k < remainders.size(); ++k, ++assigned)
        ++counts[remainders[k].second];
    return counts;
}

bool nearly(double x, double target) {
    return std::abs(x - target) <= 1e-9 * target;
}

}  // namespace

std::optional<DefinitionError> check_fractions(const WorldDef& def) {
    std::size_t fixed = 0, last = 0;
    double fsum = 0.0;
    bool by_fraction = false;
    for (std::size_t i = 0; i < def.species.size(); ++i) {
        if (def.species[i].count) {
            fixed += def.species[i].count;
        } else {
            fsum += def.species[i].fraction;
            last = i;
            by_fraction = true;
        }
    }
    // With no disk left for them the species given by fraction are refused by count (check()).
    if (!by_fraction || def.n_total <= fixed || nearly(fsum, 1.0)) return std::nullopt;
    const double left = static_cast<double>(def.n_total - fixed) / static_cast<double>(def.n_total);
    if (fixed == 0)
        return DefinitionError{species_key(last, "fraction"),
                               "the number fractions of the species add up to " + fmt(fsum) +
                                   ", not 1; change them so they do (they are shares of n_total = " +
                                   std::to_string(def.n_total) + ")"};
    if (nearly(fsum, left)) return std::nullopt;
    return DefinitionError{
        species_key(last, "fraction"),
        "the number fractions of the species given by fraction add up to " + fmt(fsum) + "; beside the " +
            std::to_string(fixed) + " disks given by count, of n_total = " + std::to_string(def.n_total) +
            ", make them add up to " + fmt(left) + " (fractions of n_total) or 1 (shares of the " +
            std::to_string(def.n_total - fixed) + " disks the counts leave)"};
}

std::optional<DefinitionError> check(const WorldDef& def) {
    const std::size_t ns = def.species.size();
    if (ns == 0) return DefinitionError{"species", "at least one species is needed"};
    double max_d = 0.0;
    for (std::size_t i = 0; i < ns; ++i) {
        const auto& s = def.species[i];
        if (!(s.mass > 0.0 && std::isfinite(s.mass)))
            return DefinitionError{species_key(i, "mass"), "mass must be > 0, got " + fmt(s.mass)};
        if (!(s.diameter > 0.0 && std::isfinite(s.diameter)))
            return DefinitionError{species_key(i, "diameter"),
                                   "diameter must be > 0, got " + fmt(s.diameter)};
        if (!(s.inertia_factor >= kSmallestInertiaFactor && s.inertia_factor <= 1.0))
            return DefinitionError{species_key(i, "inertia_factor"),
                                   "inertia factor q must be in [" + fmt(kSmallestInertiaFactor) +
                                       ", 1] (1/2 for uniform disks), got " + fmt(s.inertia_factor)};
        if (!(s.fraction >= 0.0 && s.fraction <= 1.0))
            return DefinitionError{species_key(i, "fraction"),
                                   "number fraction must be in [0, 1], got " + fmt(s.fraction)};
        if (s.count == 0 && !(s.fraction > 0.0 && s.fraction <= 1.0))
            return DefinitionError{species_key(i, "count"),
                                   "give a count >= 1 or a number fraction in (0, 1] with n_total"};
        max_d = std::max(max_d, s.diameter);
    }
    if (auto e = check_fractions(def)) return e;
    const auto counts = resolve_counts(def);
    std::size_t n = 0;
    for (auto c : counts) n += c;
    if (n < 1) return DefinitionError{"n_total", "the number of particles N must be >= 1"};
    if (n > (std::size_t{1} << 31))
        return DefinitionError{"n_total", "N = " + std::to_string(n) + " exceeds the engine's limit of 2^31"};
    for (std::size_t i = 0; i < ns; ++i)
        if (counts[i] == 0)
            return DefinitionError{species_key(i, "fraction"),
                                   "species " + std::to_string(i) + " gets no particle with n_total = " +
                                       std::to_string(def.n_total) + "; raise n_total or the fraction"};

    if (def.alpha.empty() && !(def.alpha_all >= 0.0 && def.alpha_all <= 1.0))
        return DefinitionError{"alpha",
                               "normal restitution alpha must be in [0, 1], got " + fmt(def.alpha_all)};
    if (def.alpha_t.empty() && !(def.alpha_t_all >= -1.0 && def.alpha_t_all <= 1.0))
        return DefinitionError{
            "alpha_t", "tangential restitution alpha_t must be in [-1, 1], got " + fmt(def.alpha_t_all)};
    if (auto e = check_matrix(def.alpha, ns, "alpha", 0.0, 1.0)) return e;
    if (auto e = check_matrix(def.alpha_t, ns, "alpha_t", -1.0, 1.0)) return e;

    if ((def.bottom.kind == WallKind::Periodic) != (def.top.kind == WallKind::Periodic))
        return DefinitionError{"walls", "periodic y needs both bottom and top set to periodic"};
    if (!(def.gravity >= 0.0 && std::isfinite(def.gravity)))
        return DefinitionError{"gravity",
                               "gravity g must be >= 0 (it points along -y), got " + fmt(def.gravity)};
    if (def.gravity > 0.0 && def.bottom.kind == WallKind::Periodic)
        return DefinitionError{"gravity",
                               "gravity needs walls at y = 0 and y = ly (a periodic y has no floor)"};
    std::optional<DefinitionError> err;
    if (!wall_ok(def.bottom, "bottom", err) || !wall_ok(def.top, "top", err)) return err;

    if (!(def.aspect > 0.0 && std::isfinite(def.aspect)))
        return DefinitionError{"aspect", "aspect ratio ly/lx must be > 0, got " + fmt(def.aspect)};
    if (def.lx == 0.0 && def.ly == 0.0) {
        if (!(def.eta0 > 0.0 && def.eta0 < kClosePacking))
            return DefinitionError{"eta0", "packing fraction eta0 must be in (0, " + fmt(kClosePacking) +
                                               ") (hexagonal close packing), got " + fmt(def.eta0)};
    } else if (!(def.lx > 0.0 && def.ly > 0.0 && std::isfinite(def.lx) && std::isfinite(def.ly))) {
        return DefinitionError{"lx",
                               "box sides lx and ly must both be > 0 (or both 0 to derive them from eta0)"};
    }
    const WorldDef r = resolve(def);
    if (r.lx < 3.0 * max_d)
        return DefinitionError{"lx", "box width lx = " + fmt(r.lx) +
                                         " must be at least 3 largest diameters (" + fmt(3.0 * max_d) +
                                         ") for the periodic cell list"};
    if (is_periodic_y(r) ? r.ly < 3.0 * max_d : r.ly - wall_reach(r.bottom) - wall_reach(r.top) <= max_d)
        return DefinitionError{
            "ly", "box height ly = " + fmt(r.ly) + " is too small for a disk of diameter " + fmt(max_d) +
                      (is_periodic_y(r) ? " (periodic y needs >= 3 diameters)"
                                        : " between the walls' reach (amplitudes included)")};
    const double eta = r.eta0;  // resolve() sets it to the actual packing fraction
    if (!(eta < kClosePacking))
        return DefinitionError{"eta0", "packing fraction " + fmt(eta) + " is at or beyond close packing (" +
                                           fmt(kClosePacking) + ")"};
    if (!(def.initial.temperature > 0.0 && std::isfinite(def.initial.temperature)))
        return DefinitionError{"initial.temperature",
                               "initial temperature must be > 0, got " + fmt(def.initial.temperature)};
    // Checked with driving off too: a live switch to white noise (the explorer) starts from them.
    if (!(def.driving.strength > 0.0 && std::isfinite(def.driving.strength)))
        return DefinitionError{"driving.strength",
                               "white-noise strength xi0^2 must be > 0, got " + fmt(def.driving.strength)};
    if (!(def.driving.kick_rate > 0.0 && std::isfinite(def.driving.kick_rate)))
        return DefinitionError{"driving.kick_rate",
                               "kick rate per disk must be > 0, got " + fmt(def.driving.kick_rate)};
    if (!(def.engine.tc >= 0.0 && std::isfinite(def.engine.tc)))
        return DefinitionError{"engine.tc",
                               "TC-model duration must be >= 0 (0 = off), got " + fmt(def.engine.tc)};
    if (!(def.engine.collapse_dt >= 0.0) || def.engine.collapse_streak < 2)
        return DefinitionError{"engine.collapse_streak",
                               "collapse guard needs collapse_dt >= 0 and a streak >= 2"};
    if (!(def.engine.cell_occupancy > 0.0))
        return DefinitionError{"engine.cell_occupancy", "cell occupancy must be > 0"};
    if (!(def.engine.overlap_tolerance >= 0.0 && def.engine.overlap_tolerance < 0.1))
        return DefinitionError{"engine.overlap_tolerance", "overlap tolerance must be in [0, 0.1)"};
    return std::nullopt;
}

std::string species_label(const std::string& name, std::size_t i) {
    return name.empty() ? std::to_string(i + 1) : name;
}

WorldDef resolve(const WorldDef& def) {
    WorldDef r = def;
    const std::size_t ns = def.species.size();
    const auto counts = resolve_counts(def);
    r.n_total = 0;
    for (std::size_t i = 0; i < ns; ++i) {
        r.species[i].count = counts[i];
        r.species[i].fraction = 0.0;
        r.species[i].name = species_label(r.species[i].name, i);
        r.n_total += counts[i];
    }
    if (r.alpha.empty()) r.alpha.assign(ns * ns, def.alpha_all);
    if (r.alpha_t.empty()) r.alpha_t.assign(ns * ns, def.alpha_t_all);
    if (r.lx == 0.0 && r.ly == 0.0) {
        const double box = disk_area(r) / def.eta0;
        r.lx = std::sqrt(box / def.aspect);
        r.ly = def.aspect * r.lx;
    }
    r.eta0 = packing_fraction(r);
    return r;
}

double packing_fraction(const WorldDef& r) {
    return disk_area(r) / (r.lx * r.ly);
}

}  // namespace vg
