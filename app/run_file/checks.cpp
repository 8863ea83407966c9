// Checks of a run file that need more than one table: engine parameter names as run-file keys,
// --n scaling the composition, and the refusal of a gas with no steady state.
#include <algorithm>
#include <map>

#include "app/cli_errors.hpp"
#include "app/run_file/parts.hpp"

namespace vg::app::reading {

// Engine parameter names (DefinitionError::parameter) -> run-file keys.
std::string run_file_key(const std::string& parameter) {
    static const std::map<std::string, std::string> keys = {
        {"alpha", "restitution.alpha"},
        {"alpha_t", "restitution.alpha_t"},
        {"alpha_all", "restitution.alpha"},
        {"alpha_t_all", "restitution.alpha_t"},
        {"lx", "box.lx"},
        {"ly", "box.ly"},
        {"eta0", "box.eta0"},
        {"aspect", "box.aspect"},
        {"n_total", "particles.n"},
        {"species", "species"},
        {"seed", "seed"},
        {"initial.temperature", "initial.temperature"},
        {"initial.placement", "initial.placement"},
        {"bottom", "walls.bottom"},
        {"top", "walls.top"},
    };
    if (auto it = keys.find(parameter); it != keys.end()) return it->second;
    if (parameter.starts_with("bottom.") || parameter.starts_with("top.")) return "walls." + parameter;
    return parameter;
}

// --n: the composition the run file resolves to at its own [particles] n (counts fixed, fractions
// sharing the rest, as vg::resolve() splits them) becomes number fractions of n disks. Scaling the
// counts alone would turn A count = 100, B fraction = 0.5 (n = 200: 100 + 100) into 267 + 133 at
// n = 400 instead of 200 + 200.
void scale_composition(const std::string& label, WorldDef& w, std::size_t n) {
    double fixed = 0.0, fsum = 0.0;
    for (const auto& s : w.species) {
        if (s.count > 0)
            fixed += static_cast<double>(s.count);
        else
            fsum += s.fraction;
    }
    const double rest = std::max(static_cast<double>(w.n_total) - fixed, 0.0);
    if (fixed > 0.0 && fsum > 0.0 && rest == 0.0) {
        throw UsageError(
            label + ": the run file gives " + shortest(fixed) +
            " disks by species count and its particles.n = " + std::to_string(w.n_total) +
            " leaves none for the species given by fraction, so there is no composition to scale; "
            "raise particles.n in the run file, or give every species a count");
    }
    const double total = fixed + (fsum > 0.0 ? rest : 0.0);
    for (auto& s : w.species) {
        if (s.count > 0)
            s.fraction = static_cast<double>(s.count) / total;
        else if (fsum > 0.0)
            s.fraction = fixed > 0.0 ? rest * s.fraction / fsum / total : s.fraction / fsum;
        s.count = 0;
    }
    w.n_total = n;
}

// Energy enters through sawtooth and sinusoidal walls and white-noise driving, and leaves only
// through inelastic collisions (alpha_ij < 1), rotational loss (rough disks with |alpha_t_ij| < 1)
// and thermal walls. With a source and no sink it grows without bound: no steady state, and the
// collision rate, hence the cost of each time unit, grows with it (the run never ends). Only this
// clear case is refused; every other combination has a sink.
void require_steady_state(const Context& ctx, const toml::table& table, const WorldDef& w) {
    if (w.bottom.kind == WallKind::Thermal || w.top.kind == WallKind::Thermal) return;
    std::string sources;
    auto add = [&](const std::string& s) { sources += (sources.empty() ? "" : " and ") + s; };
    auto injects = [](WallKind k) { return k == WallKind::Sawtooth || k == WallKind::Sinusoidal; };
    if (injects(w.bottom.kind) && injects(w.top.kind) && w.bottom.kind == w.top.kind) {
        add(std::string(to_string(w.bottom.kind)) + " walls");
    } else {
        if (injects(w.bottom.kind)) add(std::string("a ") + to_string(w.bottom.kind) + " bottom wall");
        if (injects(w.top.kind)) add(std::string("a ") + to_string(w.top.kind) + " top wall");
    }
    if (w.driving.kind == Driving::WhiteNoise) add("white-noise driving");
    auto every = [](const std::vector<double>& m, double scalar, auto pred) {
        return m.empty() ? pred(scalar) : std::all_of(m.begin(), m.end(), pred);
    };
    if (sources.empty()) {
        // No source: an elastic gas keeps its energy (equilibrium, steady from the start); one that
        // dissipates cools for ever (Haff's law) and `run` would call some moment of it "steady".
        const bool elastic = every(w.alpha, w.alpha_all, [](double a) { return a == 1.0; }) &&
                             every(w.alpha_t, w.alpha_t_all, [](double a) { return a == -1.0 || a == 1.0; });
        if (elastic || resolve(w).n_total < 2) return;  // one disk has no partner to lose energy to
        const std::string key = "walls.kind";
        const toml::node* at = table.at_path("walls.kind").node();
        if (!at) at = table.at_path("walls.bottom.kind").node();
        fail(ctx, at, key,
             "no energy input (" + std::string(to_string(w.bottom.kind)) + " / " + to_string(w.top.kind) +
                 " walls, no driving) with inelastic disks: the gas cools for ever and has no steady state "
                 "for `run` to measure; make a wall sawtooth or thermal (walls.kind = \"sawtooth\"), add "
                 "white-noise driving (driving.kind = \"white_noise\"), or watch the cooling with `vibrogas "
                 "render`");
    }
    // One disk has no partner to lose energy to, whatever alpha (w has passed check(): resolvable).
    if (resolve(w).n_total == 1) {  // resolve() sets n_total to the sum of the counts
        const std::string key =
            w.species.size() == 1 && w.species[0].count == 1 ? species_key(0) + ".count" : "particles.n";
        // --n rescales after the file is read: name the flag, not the file's own line.
        const bool by_flag = std::any_of(ctx.origins.begin(), ctx.origins.end(),
                                         [](const auto& o) { return o.key == "particles.n"; });
        fail(ctx, by_flag ? nullptr : table.at_path(key).node(), key,
             "one disk with " + sources +
                 " and no thermal wall: it has no collision partner to dissipate the energy put in, so its "
                 "energy "
                 "grows without bound and there is no steady state to measure; use at least 2 disks, or make "
                 "a "
                 "wall thermal (walls.kind = \"thermal\")");
    }
    if (!every(w.alpha, w.alpha_all, [](double a) { return a == 1.0; })) return;
    if (!every(w.alpha_t, w.alpha_t_all, [](double a) { return a == -1.0 || a == 1.0; })) return;
    const bool smooth = every(w.alpha_t, w.alpha_t_all, [](double a) { return a == -1.0; });
    const std::string key = "restitution.alpha";
    fail(ctx, table.at_path(key).node(), key,
         std::string("every alpha_ij = 1 (elastic disks") +
             (smooth ? "" : ", alpha_t = +-1: no rotational loss") + ") with " + sources +
             " and no thermal wall: nothing dissipates the energy put in, so it grows without bound and "
             "there is "
             "no steady state to measure; lower alpha below 1 (the paper's gas has 0.9), or make a wall "
             "thermal "
             "(walls.kind = \"thermal\")");
}

}  // namespace vg::app::reading
