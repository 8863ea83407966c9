#pragma once
// Run files: a TOML description of one simulation (the world, how to reach and detect the steady
// state, how long to average, what to measure, where to write), turned into typed definitions.
//
// Layout (every key optional; assets/presets/default.toml shows them all with their defaults):
//   seed = 1                      title = "..."       gravity = 0.0 (g along -y)
//   [box]          lx, ly | eta0, aspect
//   [particles]    n                              (total, used with species fractions; default 500)
//   [[species]]    name, mass, diameter, count | fraction, inertia_factor
//   [restitution]  alpha, alpha_t                 (scalar, or an ns x ns array of arrays)
//   [walls]        kind ("periodic" | "elastic" | "sawtooth" | "thermal" | "sinusoidal"), velocity,
//                  temperature, redraw_tangential, amplitude, frequency, phase   (both walls)
//   [walls.bottom] / [walls.top]  the same keys, overriding [walls] for one side
//   [initial]      temperature, placement ("random" | "lattice" | "given"), velocities ("gaussian" |
//                  "fixed_speed"); [initial.given] position = [[x, y], ...], velocity, omega
//   [driving]      kind ("none" | "white_noise"), strength, convention ("equal_velocity_kicks" |
//                  "equal_force"), kick_rate, remove_drift   (homogeneous white-noise heating;
//                  kick_rate = "auto" (the default): kicks per Enskog collision, RunFile)
//   [engine]       validate_every, overlap_tolerance, cell_occupancy, collapse_dt, collapse_streak, tc
//   [steady]       window_time, windows, tolerance, min_time, max_time
//   [average]      time, collisions, sample_interval, blocks
//   [observables]  bins, mid_cell, bulk, fit_window, cy_slices, gx, gx_halfwidth, ...
//   [output]       dir, progress ("auto" | "bar" | "lines" | "none"), progress_interval,
//                  trajectory_precision ("single" | "double": floats of DIR/trajectory.h5)
//
// Overrides "--set key=value" use dotted keys ("walls.bottom.kind=thermal", "species[1].mass=3");
// the value is read as a TOML value, or as a string when it is not one (so kind=thermal works).
// Spaces around the key and the value are ignored; an index must be a number.
//
// Built-in defaults (a key left out) are those of assets/presets/default.toml, the paper's default
// gas (alpha = 0.9); tests/app/presets_test.cpp compares the two key by key. output.dir defaults to
// out/<run file name without .toml>, the folder every preset names.
//
// Rules beyond types and ranges: every number is finite (TOML allows inf and nan); species names
// are distinct (an unnamed species is called by its number, "1", "2", ...), not blank, not "all"
// (the P_all column) and without commas, quotes or control characters (they are CSV column names).

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "engine/world_def.hpp"

namespace vg::app {

// Steady-state criterion (engine/observables/steady_state.hpp, applied by app/run/command.cpp):
// consecutive windows, each of `window_collisions` pair collisions per disk (or of `window_time`
// when that is given; the last window is cut at `max_time`). The state is steady once the last
// `windows` windows each hold at least `min_collisions` collisions per disk, each window's mean
// kinetic energy differs from the one before (and the last from the one before the first) by no
// more than max(tolerance E, 3 standard errors of the two windows' own fluctuations), and the
// energy balance over them holds, |sum injected - sum dissipated| <= tolerance max(sum exchanged,
// |sum injected|) (injected: net energy from walls and driving; exchanged: the gross |energy
// change| of wall hits and kicks; energy lost with none given never balances). Averaging starts at
// the end of the first steady window at a time >= `min_time`, or at `max_time` at the latest, or
// when a stop is requested; run.json says which ("steady", "max_time", "interrupted") and
// summary.json's warnings say why a run hit the cap.
struct SteadyStateDef {
    double window_time = 0.0;         // simulated time per window; 0 = sized by window_collisions
    double window_collisions = 50.0;  // collisions per disk per window (when window_time = 0)
    double min_collisions = 10.0;     // fewest collisions per disk a window needs to count as steady
    int windows = 3;                  // consecutive stationary windows required (>= 1)
    double tolerance = 0.05;          // relative tolerance on the energy trend and on the balance
    double min_time = 0.0;            // never start averaging before this time
    double max_time = 0.0;            // cap: start averaging at this time regardless; 0 = 50 windows
};

struct AverageDef {
    double time = 0.0;             // simulated averaging time (used when > 0; 40000 if neither is given)
    std::uint64_t collisions = 0;  // or a number of pair collisions (used when time == 0)
    double sample_interval = 0.0;  // sim time between profile samples; 0 = derived
    int blocks = 10;               // blocks for the error bars (block averaging, >= 2)
};

struct ObservablesDef {
    int bins = 50;                                   // y slices of the profiles
    std::pair<double, double> mid_cell{0.4, 0.6};    // pooled "mid-cell" region, in units of L
    std::pair<double, double> bulk{0.2, 0.8};        // bulk region of P(c_x) and P_yy flatness
    std::pair<double, double> flatness{0.1, 0.9};    // region of the P_yy flatness measure
    std::pair<double, double> fit_window{0.5, 0.8};  // y window of the eq. (8) fit
    int cy_slices = 10;                              // height slices of P(c_y) over [0, L/2]
    int cx_slices = 5;                               // height slices of P(c_x) over [0, L/2]
    int pdf_bins = 120;                              // bins of the rescaled velocity PDFs
    double pdf_range = 6.0;                          // |c| range of the velocity PDFs
    std::vector<double> gx{0.2, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0};  // mu(alpha_1d | g_x) windows
    double gx_halfwidth = 0.1;                                       // relative half-width of each g_x window
    std::pair<double, double> alpha1d_range{-10.0, 10.0};            // linear histogram of alpha_1d
    std::pair<double, double> tail_range{2.0, 50.0};                 // alpha_1d > 1 tail fit range
    std::pair<double, double> beta_range{0.0, 3.0};
};

enum class ProgressMode { Auto, Bar, Lines, None };

// The float type of the particle data in DIR/trajectory.h5 (app/trajectory/h5md_layout.hpp).
// Single (float32, 7 significant digits, as HOOMD's GSD stores positions) by default: it meets the
// trajectory's cost target and resolves positions to ~1e-7 L; the exact state is a checkpoint's.
enum class TrajectoryPrecision { Single, Double };

struct OutputDef {
    std::string dir = "out";  // set by the parser to out/<run file stem> when not given
    ProgressMode progress = ProgressMode::Auto;
    double progress_interval = 2.0;  // wall-clock seconds between progress lines
    // --trajectory-every: simulated time between frames of DIR/trajectory.h5; 0 = no trajectory.
    double trajectory_every = 0.0;
    TrajectoryPrecision trajectory_precision = TrajectoryPrecision::Single;
    // --checkpoint-every: simulated time between checkpoints (DIR/checkpoint.vgck); 0 = only when
    // stopped by a signal.
    double checkpoint_every = 0.0;
};

struct RunFile {
    std::string path;  // file it was read from
    std::string title;
    WorldDef world;  // checked with vg::check(); not resolved
    // driving.kick_rate left out or "auto": with white-noise driving, world.driving.kick_rate is
    // obs::kKicksPerEnskogCollision times the gas's predicted Enskog collision rate
    // (engine/observables/white_noise.hpp); an elastic gas (no steady state to predict) keeps 1.
    SteadyStateDef steady;
    AverageDef average;
    ObservablesDef observables;
    OutputDef output;
    bool auto_kick_rate = true;  // see world
};

// A command-line flag that stands for run-file keys (`--alpha 0.8` is restitution.alpha = 0.8).
// Messages about those keys name the flag as the user typed it, not the key.
struct FlagOverride {
    std::string flag;               // as shown in messages, e.g. "--alpha 0.8"
    std::vector<std::string> sets;  // the "key=value" assignments it stands for
};

// What `vibrogas run` adds to a run file beyond --set.
struct LoadOptions {
    std::vector<FlagOverride> flags;  // applied first, in order (the --set overrides come after)
    // --n: the total number of disks. The composition is the one the run file resolves to at its own
    // [particles] n (species counts fixed, fractions sharing the rest), kept and scaled to n disks.
    std::optional<std::size_t> n_total;
    // `vibrogas run`: refuse a world with no steady state (energy injected and never dissipated: every
    // alpha_ij = 1 and no rotational loss, no thermal wall, and a sawtooth or sinusoidal wall or
    // white-noise driving). Off for `render`, which runs a fixed simulated time: a gas heating up is
    // a finite movie. Not in vg::check(), which refuses only parameters a World cannot be built from.
    bool require_steady_state = false;
};

// The key of a "key = value" override, without the spaces around it.
std::string assignment_key(const std::string& assignment);

// Reads and validates a run file (which must be a regular, readable file), applying the flags of
// `options`, then the "key=value" overrides in order. Throws UsageError with one line naming
// file:line and key (or "--set key", or the flag as typed) for malformed TOML, unknown keys, wrong
// types and out-of-range values, and naming the parameter when vg::check() refuses the world.
RunFile load_run_file(const std::string& path, const std::vector<std::string>& set_overrides,
                      const LoadOptions& options = {});

// The same from TOML text (tests; `name` stands in for the file name in messages).
RunFile parse_run_file(const std::string& toml_text, const std::string& name,
                       const std::vector<std::string>& set_overrides, const LoadOptions& options = {});

// Every parameter after defaults, for the run manifest.
nlohmann::json to_json(const RunFile& run);

}  // namespace vg::app
