// Explorer::value: the explorer's state by name, as `expect KEY OP VALUE` (and later /state.json)
// reads it. Run-file keys give the value in force in the engine's world.
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "app/explore/explorer.hpp"
#include "app/number_format.hpp"
#include "app/run_file/run_file.hpp"
#include "engine/wall_kind_names.hpp"

namespace vg::app::explore {
namespace {

std::string num(double v) {
    return shortest(v);
}

std::optional<std::string> wall_value(const WallDef& w, const std::string& field) {
    if (field == "kind") return std::string(name_of(kWallKindNames, w.kind));
    if (field == "velocity") return num(w.velocity);
    if (field == "temperature") return num(w.temperature);
    if (field == "amplitude") return num(w.amplitude);
    if (field == "frequency") return num(w.frequency);
    return std::nullopt;
}

}  // namespace

std::optional<std::string> Explorer::value(const std::string& key) const {
    const ExplorerState& s = state_;
    const EngineFrame& f = s.frame;
    const Snapshot& snap = f.live.snapshot;
    const WorldDef& d = f.definition;
    const std::map<std::string, std::function<std::string()>> values = {
        {"time", [&] { return num(snap.time); }},
        {"collisions", [&] { return num(static_cast<double>(snap.counters.collisions)); }},
        {"events", [&] { return num(static_cast<double>(snap.counters.events)); }},
        {"N", [&] { return num(static_cast<double>(snap.size())); }},
        {"playing", [&] { return std::string(s.playing ? "true" : "false"); }},
        {"speed", [&] { return s.speed > 0 ? num(s.speed) : std::string("max"); }},
        {"color", [&] { return std::string(render::colour_mode_name(s.color)); }},
        {"arrows", [&] { return std::string(s.arrows ? "on" : "off"); }},
        {"colormap",
         [&] {
             return s.colourmap ? std::string(render::colourmap_name(*s.colourmap)) : std::string("auto");
         }},
        {"color_species",
         [&] {
             if (!s.color_species || *s.color_species >= d.species.size()) return std::string("auto");
             const std::string& name = d.species[*s.color_species].name;
             return name.empty() ? std::to_string(*s.color_species + 1) : name;
         }},
        {"zoom", [&] { return num(s.zoom); }},
        {"view.x", [&] { return num(std::isfinite(s.view_x) ? s.view_x : 0.5 * snap.lx); }},
        {"view.y",
         [&] { return num(std::isfinite(s.view_y) ? s.view_y : 0.5 * (snap.y_min() + snap.y_max())); }},
        {"trail", [&] { return num(s.trail); }},
        {"panel", [&] { return std::string(s.panel_open ? "open" : "closed"); }},
        {"size", [&] { return std::to_string(s.width) + "x" + std::to_string(s.height); }},
        {"T", [&] { return num(f.temperature); }},
        {"T.window", [&] { return num(f.temperature_window); }},
        {"window.start", [&] { return num(f.window_start); }},
        {"window.samples", [&] { return num(static_cast<double>(f.window_samples)); }},
        {"window.reason", [&] { return f.window_reason; }},
        {"energy.residual", [&] { return num(f.energy_residual); }},
        {"log.size", [&] { return num(static_cast<double>(f.log.size())); }},
        {"pending_restart", [&] { return num(static_cast<double>(s.pending_restart.size())); }},
        {"recording", [&] { return std::string(s.recording.empty() ? "off" : "on"); }},
        {"selected", [&] { return f.selected ? std::to_string(f.selected->index) : std::string("none"); }},
        {"restitution.alpha", [&] { return num(d.alpha.empty() ? 1.0 : d.alpha.front()); }},
        {"restitution.alpha_t", [&] { return num(d.alpha_t.empty() ? -1.0 : d.alpha_t.front()); }},
        {"gravity", [&] { return num(d.gravity); }},
        {"driving.kind",
         [&] { return std::string(d.driving.kind == Driving::None ? "none" : "white_noise"); }},
        {"driving.strength", [&] { return num(d.driving.strength); }},
        {"stopped", [&] { return std::string(f.stopped ? "true" : "false"); }},
        {"stopped.time", [&] { return f.stopped ? num(f.stopped->time) : std::string("none"); }},
        {"stopped.reason", [&] { return f.stopped ? f.stopped->reason : std::string("none"); }},
        {"compare", [&] { return s.compare ? s.compare->key + "=" + s.compare->value : std::string("off"); }},
    };
    if (const auto it = values.find(key); it != values.end()) return it->second();
    // Compare mode's second world: compare.time, compare.T, compare.T.window, compare.N, ...
    if (key.rfind("compare.", 0) == 0) {
        if (f.twin.empty()) return std::string("off");
        const EngineFrame& b = f.twin.front();
        const std::string field = key.substr(8);
        if (field == "time") return num(b.live.snapshot.time);
        if (field == "collisions") return num(static_cast<double>(b.live.snapshot.counters.collisions));
        if (field == "N") return num(static_cast<double>(b.live.snapshot.size()));
        if (field == "T") return num(b.temperature);
        if (field == "T.window") return num(b.temperature_window);
        if (field == "energy.residual") return num(b.energy_residual);
        if (field == "restitution.alpha")
            return num(b.definition.alpha.empty() ? 1.0 : b.definition.alpha.front());
        if (field == "gravity") return num(b.definition.gravity);
        return std::nullopt;
    }
    if (key.rfind("plot.", 0) == 0) {
        const std::string name = key.substr(5);
        for (const char* n : kPlotNames)
            if (name == n) return std::string(s.plots_off.count(name) ? "off" : "on");
        return std::nullopt;
    }
    for (const char* side : {"bottom", "top"}) {
        const std::string prefix = std::string("walls.") + side + ".";
        if (key.rfind(prefix, 0) == 0)
            return wall_value(std::string(side) == "bottom" ? d.bottom : d.top, key.substr(prefix.size()));
    }
    if (key.rfind("selected.", 0) == 0 && f.selected) {
        const DiskInfo& x = *f.selected;
        const std::string field = key.substr(9);
        if (field == "species") return x.species_name;
        if (field == "x") return num(x.position.x);
        if (field == "y") return num(x.position.y);
        if (field == "vx") return num(x.velocity.x);
        if (field == "vy") return num(x.velocity.y);
        if (field == "omega") return num(x.omega);
        if (field == "energy") return num(x.kinetic_energy);
        if (field == "energy_over_T") return num(x.kinetic_energy / x.local_temperature);
        if (field == "collisions") return num(static_cast<double>(x.collisions.size()));
        return std::nullopt;
    }
    if (key.rfind("selected.", 0) == 0) return std::string("none");
    return std::nullopt;
}

}  // namespace vg::app::explore
