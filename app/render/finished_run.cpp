#include "app/render/finished_run.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli_errors.hpp"
#include "app/compare/run_folder.hpp"
#include "engine/observables/pdf_table.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/wall_kind_names.hpp"
#include "render/draw/obs_plots.hpp"

namespace vg::app {
namespace {

namespace fs = std::filesystem;

std::vector<obs::Column> columns_of(const compare::Table& t) {
    std::vector<obs::Column> out;
    for (const compare::Column& c : t.columns) out.push_back({c.name, c.value, c.error});
    return out;
}

const compare::Table* table(const compare::RunFolder& r, const std::string& file) {
    for (const compare::Table& t : r.tables)
        if (t.file == file) return &t;
    return nullptr;
}

double number_at(const nlohmann::json& j, std::initializer_list<const char*> path, double fallback) {
    const nlohmann::json* at = &j;
    for (const char* key : path) {
        if (!at->is_object() || !at->contains(key)) return fallback;
        at = &(*at)[key];
    }
    return at->is_number() ? at->get<double>() : fallback;
}

}  // namespace

render::PlotPanels finished_run_panels(const fs::path& dir) {
    const compare::RunFolder run = compare::read_run_folder(dir);  // UsageError when it is none
    const std::string where = "--profiles-from " + dir.string();
    nlohmann::json manifest;
    {
        std::ifstream in(dir / "run.json");
        manifest = nlohmann::json::parse(in, nullptr, false);  // read_run_folder parsed it already
    }
    if (manifest.value("complete", true) == false)
        throw UsageError(where +
                         ": the run was interrupted (run.json \"complete\": false); its profiles "
                         "are not converged: run it to the end first");
    const compare::Table& p = *table(run, "profiles.csv");  // read_run_folder requires it
    obs::Profiles profiles;
    profiles.y = p.x;
    profiles.columns = columns_of(p);
    // Species from the per-species columns ("rho_<name>"): gamma is drawn for mixtures only.
    for (const obs::Column& c : profiles.columns)
        if (c.name.starts_with("rho_")) profiles.species_names.push_back(c.name.substr(4));
    if (profiles.y.empty() || profiles.find("eta") == nullptr)
        throw UsageError(where + ": profiles.csv has no rows or no eta column (a damaged file: run again)");
    const double eta0 = number_at(manifest, {"resolved", "eta0"}, 0.0);
    obs::PdfTable cx, mu;
    if (const compare::Table* t = table(run, "distributions/cx.csv")) {
        cx.x_name = t->x_name;
        cx.x = t->x;
        cx.columns = columns_of(*t);
    }
    if (const compare::Table* t = table(run, "distributions/alpha1d.csv")) {
        mu.x_name = t->x_name;
        mu.x = t->x;
        mu.columns = columns_of(*t);
    }
    // The axis titles' units from the run's walls (run.json's parameters, as the run file names them).
    auto wall = [&](const char* side) {
        WallKind kind = WallKind::Periodic;
        const nlohmann::json* j = &manifest;
        for (const char* key : {"parameters", "walls", side, "kind"}) {
            if (!j->is_object() || !j->contains(key)) return kind;
            j = &(*j)[key];
        }
        if (j->is_string()) {
            for (const auto& c : kWallKindNames)
                if (c.name == j->get<std::string>()) kind = c.value;
        }
        return kind;
    };
    render::PlotPanels panels =
        render::observable_panels(profiles, eta0, &cx, &mu, render::plot_units(wall("bottom"), wall("top")));
    // What they average over: run.json's averaging window.
    const double t0 = number_at(manifest, {"averaging", "began_at_time"}, -1.0);
    const double t1 = number_at(manifest, {"averaging", "ended_at_time"}, -1.0);
    const double samples = number_at(manifest, {"averaging", "samples"}, -1.0);
    // The folder as given (the renderer shortens a long path from the left, ".../default").
    std::string shown = dir.lexically_normal().generic_string();
    while (shown.size() > 1 && shown.back() == '/') shown.pop_back();
    std::string span = "final profiles of run " + shown;
    if (t0 >= 0 && t1 > t0 && samples > 0)
        span += ", " + render::averaging_span(t0, t1, static_cast<std::size_t>(samples));
    render::set_span(panels, span);
    return panels;
}

}  // namespace vg::app
