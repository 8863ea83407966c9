// Every parameter of a run file after defaults, for the manifest (run.json).
#include <nlohmann/json.hpp>

#include "app/run_file/parts.hpp"

namespace vg::app {

using namespace reading;  // name_of and the names of app/run_file/parts.hpp

namespace {
nlohmann::json wall_json(const WallDef& w) {
    return {{"kind", to_string(w.kind)},
            {"velocity", w.velocity},
            {"temperature", w.temperature},
            {"redraw_tangential", w.redraw_tangential},
            {"amplitude", w.amplitude},
            {"frequency", w.frequency},
            {"phase", w.phase}};
}
nlohmann::json pair_json(std::pair<double, double> p) {
    return nlohmann::json::array({p.first, p.second});
}
}  // namespace

nlohmann::json to_json(const RunFile& run) {
    const WorldDef& w = run.world;
    nlohmann::json species = nlohmann::json::array();
    for (const auto& s : w.species) {
        species.push_back({{"name", s.name},
                           {"mass", s.mass},
                           {"diameter", s.diameter},
                           {"count", s.count},
                           {"fraction", s.fraction},
                           {"inertia_factor", s.inertia_factor}});
    }
    nlohmann::json j;
    j["title"] = run.title;
    j["seed"] = w.seed;
    j["gravity"] = w.gravity;
    j["box"] = {{"lx", w.lx}, {"ly", w.ly}, {"eta0", w.eta0}, {"aspect", w.aspect}};
    j["particles"] = {{"n", w.n_total}};
    j["species"] = species;
    j["restitution"] = {
        {"alpha", w.alpha.empty() ? nlohmann::json(w.alpha_all) : nlohmann::json(w.alpha)},
        {"alpha_t", w.alpha_t.empty() ? nlohmann::json(w.alpha_t_all) : nlohmann::json(w.alpha_t)}};
    j["walls"] = {{"bottom", wall_json(w.bottom)}, {"top", wall_json(w.top)}};
    j["initial"] = {{"temperature", w.initial.temperature},
                    {"placement", name_of(kPlacements, w.initial.placement)},
                    {"given_particles", w.initial.given.position.size()},
                    {"velocities", name_of(kVelocityStarts, w.initial.velocities)}};
    j["driving"] = {{"kind", name_of(kDrivings, w.driving.kind)},
                    {"strength", w.driving.strength},
                    {"convention", name_of(kConventions, w.driving.convention)},
                    // "auto" resolved to a number when the gas is driven (run_file.hpp).
                    {"kick_rate", run.auto_kick_rate && w.driving.kind == Driving::None
                                      ? nlohmann::json("auto")
                                      : nlohmann::json(w.driving.kick_rate)},
                    {"remove_drift", w.driving.remove_drift}};
    j["engine"] = {
        {"validate_every", w.engine.validate_every},   {"overlap_tolerance", w.engine.overlap_tolerance},
        {"cell_occupancy", w.engine.cell_occupancy},   {"collapse_dt", w.engine.collapse_dt},
        {"collapse_streak", w.engine.collapse_streak}, {"tc", w.engine.tc}};
    j["steady"] = {{"window_time", run.steady.window_time},
                   {"windows", run.steady.windows},
                   {"tolerance", run.steady.tolerance},
                   {"min_time", run.steady.min_time},
                   {"max_time", run.steady.max_time}};
    j["average"] = {{"time", run.average.time},
                    {"collisions", run.average.collisions},
                    {"sample_interval", run.average.sample_interval},
                    {"blocks", run.average.blocks}};
    const auto& o = run.observables;
    j["observables"] = {{"bins", o.bins},
                        {"mid_cell", pair_json(o.mid_cell)},
                        {"bulk", pair_json(o.bulk)},
                        {"flatness", pair_json(o.flatness)},
                        {"fit_window", pair_json(o.fit_window)},
                        {"cy_slices", o.cy_slices},
                        {"cx_slices", o.cx_slices},
                        {"pdf_bins", o.pdf_bins},
                        {"pdf_range", o.pdf_range},
                        {"gx", o.gx},
                        {"gx_halfwidth", o.gx_halfwidth},
                        {"alpha1d_range", pair_json(o.alpha1d_range)},
                        {"tail_range", pair_json(o.tail_range)},
                        {"beta_range", pair_json(o.beta_range)}};
    j["output"] = {{"dir", run.output.dir},
                   {"progress", name_of(kProgressModes, run.output.progress)},
                   {"progress_interval", run.output.progress_interval},
                   {"trajectory_precision", name_of(kTrajectoryPrecisions, run.output.trajectory_precision)}};
    return j;
}

}  // namespace vg::app
