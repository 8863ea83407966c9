#pragma once
// What the explorer's UI shows and a person has chosen, owned by the app (the UI thread): the run
// file with the changes made so far, play/pause and speed, the view (colour mode, arrows, plots,
// panel), the selected disk, and the engine's newest frame (parameters in force, averaging window,
// log of parameter changes with their simulated times).

#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/explore/simulation.hpp"
#include "app/run_file/run_file.hpp"
#include "render/draw/colour_modes.hpp"

namespace vg::app::explore {

// The plots the panel can switch on and off, by the names the script's `plot NAME on|off` takes.
inline constexpr const char* kPlotNames[] = {"eta", "T", "A", "gamma", "Pyy", "cx", "mu"};

// Compare mode: the second world is the first one's run file with one more change, key = value.
struct Comparison {
    std::string key, value;
    std::string first_value;  // the key's value in the first world when the comparison started
    RunFile run;              // the second world's run file (the first one's, then key = value)
};

struct ExplorerState {
    std::string run_path;                      // the run file the explorer was opened with
    std::vector<std::string> overrides;        // "key=value" changes since, in order
    RunFile run;                               // run_path with the overrides (what a restart builds)
    std::vector<std::string> pending_restart;  // changes that wait for "restart" ("N = 800", ...)

    bool playing = false;
    double speed = 0.0;  // simulated time per wall second; 0 = as fast as it goes
    render::ColourMode color = render::ColourMode::Species;
    std::optional<render::ColourmapId> colourmap;  // unset: each colour mode's own
    std::optional<std::size_t> color_species;      // species-temperature's species; unset: the lightest
    bool arrows = false;
    // Zoom and pan: the box drawn zoom times larger around (view_x, view_y) (box coordinates;
    // NaN = the box's middle). The renderer keeps the view inside the box.
    double zoom = 1.0;
    double view_x = std::numeric_limits<double>::quiet_NaN(),
           view_y = std::numeric_limits<double>::quiet_NaN();
    int trail = 0;                    // past frames joined into trails
    std::set<std::string> plots_off;  // names from kPlotNames
    bool panel_open = true;
    std::optional<std::uint32_t> selected;
    int width = 1280, height = 720;

    std::optional<Comparison> compare;  // compare mode, if on

    std::string recording;  // movie file being recorded, empty = none
    std::string message;    // the last notice shown in the panel (a refused change, a file written)

    EngineFrame frame;  // the newest frame taken from the engine
};

// Whether plot `name` (kPlotNames) is this panel (matched by its axis label or title).
bool is_plot(const render::PlotData& panel, const std::string& name);

// The panels with the plots switched off removed.
render::PlotPanels shown_plots(const render::PlotPanels& all, const std::set<std::string>& off);

// Compare mode's plots: each panel of `first` with the series of the same panel of `second` drawn
// over it in the same colours, dashed and without markers, labelled "... (B)". Reference curves
// (already dashed, the same for both worlds) are not repeated.
render::PlotPanels overlay_plots(const render::PlotPanels& first, const render::PlotPanels& second);

}  // namespace vg::app::explore
