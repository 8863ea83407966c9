#pragma once
// The engine side of the explorer: one World, its live observables and the explorer's collision
// history, changed only between events by EngineCommands, and read out into EngineFrames. It is
// driven by the engine thread (engine_thread.hpp) or, in script mode, in lockstep by the script.
//
// Energy account: with E = E_kin + E_pot, E(t) - E(0) = injected + driven - dissipated + changes,
// where `changes` is the potential energy a change of gravity gives at once (m g y jumps with g;
// E_kin does not change at a parameter change). The residual of that equation is published.
//
// A world the engine cannot follow (an inelastic collapse, a stalled clock: EngineError) stops: it
// keeps its last state, advances no more, and says why (WorldStop) until it is rebuilt. A World that
// threw is never continued (engine/world.hpp), so a live change to a stopped world rebuilds it.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "app/explore/action.hpp"
#include "app/explore/collision_history.hpp"
#include "app/render/live_observables.hpp"
#include "app/run_file/run_file.hpp"
#include "engine/live_parameters.hpp"
#include "engine/world.hpp"

namespace vg::app::explore {

// One parameter change, at the simulated time it took effect.
struct ParameterChange {
    double time = 0.0;
    std::string change;  // "restitution.alpha = 0.5", "restart", "reset averages"
};

namespace cmd {
struct ApplyLive {  // live parameters, applied in place
    LiveParameters parameters;
    RunFile run;  // the run file they come from (the observables' configuration)
    std::string change;
};
struct Rebuild {  // a new world from this run file
    RunFile run;
    std::string change;
};
struct ResetAverages {
    std::optional<RunFile> run;  // a new measurement configuration, or the same
    std::string change;
};
struct SelectDisk {
    std::optional<std::uint32_t> disk;
};
struct Step {
    act::Step step;
};
// Compare mode (carried out by the Engine, which holds the second world): the first world rebuilt
// from `first` and a second one built from `second` (the same but for one key), both at time 0,
// or (`second` empty) the second world dropped.
struct Compare {
    RunFile first;
    std::optional<RunFile> second;
    std::string change;
};
}  // namespace cmd
using EngineCommand =
    std::variant<cmd::ApplyLive, cmd::Rebuild, cmd::ResetAverages, cmd::SelectDisk, cmd::Step, cmd::Compare>;

// The selected disk as the inspector shows it.
struct DiskInfo {
    std::uint32_t index = 0;
    std::uint32_t species = 0;
    std::string species_name;
    Vec2 position, velocity;
    double omega = 0.0;
    double kinetic_energy = 0.0;     // m |v|^2 / 2 + I w^2 / 2
    double local_temperature = 0.0;  // T of the profile at its height (averaging window); NaN if none yet
    std::vector<DiskCollision> collisions;  // newest first
};

// Why a world stopped advancing: the engine's message (EngineError) and the simulated time.
struct WorldStop {
    std::string reason;
    double time = 0.0;
    // Which stop (the engine's count of restarts when it happened): a frame that carries the same
    // serial as Engine::stopped() was drawn after that stop, so its time is the stop's.
    std::uint64_t serial = 0;
};

// What the engine publishes, each frame.
struct EngineFrame {
    LiveFrame live;              // snapshot, plot panels, compute rate
    std::uint64_t world_id = 0;  // bumped at every restart
    double window_start = 0.0;   // the averaging window: from here to now
    std::string window_reason;   // what started it ("start", "restitution.alpha = 0.5", ...)
    std::size_t window_samples = 0;
    double temperature = 0.0;         // mean translational kinetic energy per disk and degree of freedom
    double temperature_window = 0.0;  // its mean over the averaging window's samples
    double energy_residual = 0.0;     // see the file note; relative to the energy exchanged, if any
    std::vector<ParameterChange> log;
    std::optional<DiskInfo> selected;
    WorldDef definition;               // resolved, with the live parameters now in force
    std::optional<WorldStop> stopped;  // the world stopped (an inelastic collapse...): see the file note
    // Compare mode: the second world's frame at the same simulated time (empty: not comparing).
    std::vector<EngineFrame> twin;
};

class Simulation {
  public:
    explicit Simulation(const RunFile& run);
    ~Simulation();

    // Carries out a command at the current time (an event boundary). Throws std::invalid_argument
    // (a change the World refuses, or a step of a stopped world: it is then unchanged) or UsageError
    // (a world that cannot be built). A live change to a stopped world rebuilds it from its run file.
    void apply(const EngineCommand& c);
    // Advances `dt` in simulated time, sampling the observables `samples` times on the way; a
    // stopped world does not advance. An EngineError on the way stops the world (stopped()).
    void advance(double dt, int samples);
    void fill(EngineFrame& out);

    const std::optional<WorldStop>& stopped() const { return stopped_; }
    double time() const { return world_.time(); }
    const World& world() const { return world_; }

  private:
    void start_window(const std::string& reason);
    void rebuild(const RunFile& run, const std::string& change);
    template <class F>
    void guarded(F&& f);
    void sample();
    double total_energy() const { return world_.kinetic_energy() + world_.potential_energy(); }

    RunFile run_;
    World world_;
    std::uint64_t world_id_ = 0;
    std::unique_ptr<LiveObservables> live_;
    std::unique_ptr<CollisionHistory> history_;
    Snapshot scratch_;
    double window_start_ = 0.0;
    std::string window_reason_ = "start";
    std::size_t samples_ = 0;
    double temperature_sum_ = 0.0;
    double energy_start_ = 0.0, energy_changes_ = 0.0;
    std::vector<ParameterChange> log_;
    std::optional<std::uint32_t> selected_;
    double collision_frequency_ = -1.0;  // of the last advance (app/render/live_observables.hpp)
    std::optional<WorldStop> stopped_;
};

// One line for a stopped world: its reason, and what brings it back (set a parameter, or restart).
std::string stop_notice(const WorldStop& s);

// Mean translational kinetic energy per disk and degree of freedom, sum m |v|^2 / (2 N) in 2D.
double kinetic_temperature(const Snapshot& s);

}  // namespace vg::app::explore
