// The stages of `vibrogas run` (see run_steps.hpp and command.hpp).
//
// Design note (resumable loops). The equilibration windows, the sample intervals within them and
// the averaging samples are loops whose positions live in LoopState, not in local variables: a
// window or an interval is "open" from the moment its bounds are fixed until it is closed, and
// each loop, entered with an open one, continues it rather than starting another. A stop request
// is acted on only at the loops' checks, and the checkpoint is written right there, before the
// partial results change anything (the velocity field, a block end). A resumed run enters the same
// loops with the restored LoopState, World and accumulators and so takes the same steps as the run
// that never stopped: the World continues its pending events (World::restore re-predicts nothing),
// and advancing in pieces changes no trajectory (app/interruptible_advance.hpp).
#include "app/run/run_steps.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/checkpoint/run_match.hpp"
#include "app/interruptible_advance.hpp"
#include "app/make_world.hpp"
#include "app/number_format.hpp"
#include "app/observable_configs.hpp"
#include "app/output_files.hpp"
#include "app/run/equilibration.hpp"
#include "app/run/manifest.hpp"
#include "app/run/progress.hpp"
#include "app/run/summary.hpp"
#include "app/run/times.hpp"
#include "app/run/warnings.hpp"
#include "app/trajectory/trajectory_recorder.hpp"
#include "app/version.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/observables/restitution.hpp"
#include "engine/observables/steady_state.hpp"
#include "engine/observables/velocity_pdfs.hpp"
#include "engine/world.hpp"

namespace vg::app {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The accumulators of the averaging stage. P(c) and mu(alpha_1d) are binned in units of the local
// temperature, a field refreshed from the profile measured so far at each block end.
struct Averages {
    obs::ProfileAccumulator profiles;
    obs::VelocityPdfAccumulator velocities;
    obs::RestitutionAccumulator restitution;

    void set_field(const obs::Profiles& so_far) {
        const obs::TemperatureField field = obs::temperature_field(so_far);
        velocities.set_field(field);
        restitution.set_field(field);
    }
};

// Averaging by collisions ends only if disks collide. A gas whose disks no longer meet (one or two
// disks on paths that never cross, between elastic walls) would run for ever, so the run stops
// (exit 1) after 1000 mean times between pair collisions without one: the longer of the estimate
// 2 tau / N and the time per collision measured while equilibrating. A Poisson process goes that
// long without an event with probability e^-1000.
class CollisionWatch {
  public:
    CollisionWatch(const World& world, double tau, double t_avg0, std::uint64_t collisions_avg0)
        : collisions_avg0_(collisions_avg0), last_time_(world.time()), last_(world.counters().collisions) {
        double per_collision = 2.0 * tau / static_cast<double>(world.size());
        if (collisions_avg0 > 0)
            per_collision = std::max(per_collision, t_avg0 / static_cast<double>(collisions_avg0));
        cap_ = 1000.0 * per_collision;
    }

    // Throws (after `before_throw`) when the cap has passed since the last collision.
    template <class F>
    void check(const World& world, std::uint64_t target, F&& before_throw) {
        const std::uint64_t now = world.counters().collisions;
        if (now != last_) {
            last_ = now;
            last_time_ = world.time();
            return;
        }
        if (world.time() - last_time_ <= cap_) return;
        before_throw();
        throw std::runtime_error("averaging by collisions stopped at t = " + significant(world.time(), 6) +
                                 ": no pair collision in the last " +
                                 significant(world.time() - last_time_, 6) +
                                 " time units (1000 mean times between collisions), " +
                                 std::to_string(now - collisions_avg0_) + " of " + std::to_string(target) +
                                 " collisions done; the disks do not meet: average by time (average.time), "
                                 "or add disks");
    }

    void save(ByteWriter& out) const {
        out.put(collisions_avg0_);
        out.put(last_time_);
        out.put(last_);
        out.put(cap_);
    }
    void load(ByteReader& in) {
        collisions_avg0_ = in.get<std::uint64_t>("collision watch");
        last_time_ = in.get<double>("collision watch");
        last_ = in.get<std::uint64_t>("collision watch");
        cap_ = in.get<double>("collision watch");
    }

  private:
    std::uint64_t collisions_avg0_;
    double last_time_;
    std::uint64_t last_;
    double cap_ = 0.0;
};

// Where the run's loops stand (see the design note): with the World and the accumulators, all
// that a continuation needs.
struct LoopState {
    bool averaging = false;        // equilibration is over, the averages exist
    EquilibrationPosition eq;      // equilibration: the window under way
    SampleInterval interval;       // a sample interval under way (either stage)
    std::int32_t blocks_done = 0;  // averaging blocks closed
    double next_checkpoint = 0.0;  // simulated time of the next periodic checkpoint
    double wall_before = 0.0;      // wall-clock seconds of earlier sessions of this run

    void save(ByteWriter& out) const {
        out.tag("LOOP");
        for (bool b : {averaging, eq.window_open, interval.open}) out.put<std::uint8_t>(b);
        for (double v : {eq.window_t0, eq.window_end, interval.target, next_checkpoint, wall_before})
            out.put(v);
        out.put(eq.window_collisions);
        put_counters(out, eq.window_c0);
        out.put_values(eq.energies);
        out.put(blocks_done);
    }
    void load(ByteReader& in) {
        in.expect_tag("LOOP");
        for (bool* b : {&averaging, &eq.window_open, &interval.open}) *b = in.get_bool("run loop");
        for (double* v : {&eq.window_t0, &eq.window_end, &interval.target, &next_checkpoint, &wall_before})
            *v = in.get<double>("run loop");
        eq.window_collisions = in.get<std::uint64_t>("run loop");
        eq.window_c0 = get_counters(in);
        in.get_values(eq.energies, "window energies");
        blocks_done = in.get<std::int32_t>("run loop");
    }
};

World first_world(const RunFile& run, const RunCheckpointing& ck, const StopSignal& signals,
                  std::optional<ByteReader>& state) {
    if (!ck.resume) {
        // Asking for a stop during start-up: nothing is written when one comes then.
        try {
            return make_world(run.world, [&signals] { return signals.requested(); });
        } catch (const Stopped&) {
            throw StoppedAtStart(signals.signal());
        }
    }
    state.emplace(ck.resume->state());
    try {
        return World::restore(run.world, *state);
    } catch (const StateError& e) {
        throw CheckpointError(std::string("the checkpoint's world state is unusable (") + e.what() + ")");
    } catch (const EngineError& e) {
        throw CheckpointError(std::string("the checkpoint's world state fails validation (") + e.what() +
                              ")");
    }
}

// One `vibrogas run`, in the stages of app/run/command.hpp: start (world, run.json), equilibrate,
// average, write the results; or the same from a checkpoint. Members in the order they are made:
// the stop request first, so a signal during make_world already counts.
class RunSteps {
  public:
    RunSteps(const RunFile& run, const std::string& out_dir, std::ostream* progress_out,
             bool progress_is_terminal, const std::string& started, const StopSignal& signals,
             const RunCheckpointing& ck)
        : signals_(signals),
          run_(run),
          out_dir_(out_dir),
          ck_(ck),
          progress_(progress_out, run.output.progress, progress_is_terminal, run.output.progress_interval),
          world_(first_world(run, ck, signals, state_)),
          snap_(world_.snapshot()),
          times_(run_times(run, world_.definition())),
          advance_([this] { return stopped(); }),
          profile_config_(profile_config(run, world_, snap_)),
          detector_(run.steady.windows, run.steady.tolerance, run.steady.min_collisions),
          reference_(profile_config_) {
        if (state_) {
            restore_rest();
            return;
        }
        manifest_ = manifest_at_start(run_, world_, times_, started);
        write_json(path("run.json"), manifest_);
        if (run.output.trajectory_every > 0)
            recorder_.emplace(out_dir, run.output.trajectory_every, run, world_);
        loop_.next_checkpoint = run.output.checkpoint_every;
    }

    RunOutcome execute() {
        if (!loop_.averaging) equilibrate();
        average();
        return write_results();
    }

  private:
    bool stopped() const { return signals_.requested() || (ck_.stop_at && world_.time() >= *ck_.stop_at); }
    std::string path(const std::string& name) const { return (fs::path(out_dir_) / name).string(); }

    // --- checkpoints
    std::vector<std::uint8_t> state_bytes() const {
        ByteWriter out;
        world_.save_state(out);
        loop_.save(out);
        out.tag("RUNS");
        out.put(static_cast<std::uint8_t>(start_));
        out.put(t_avg0_);
        out.put(e_avg0_);
        put_counters(out, c_avg0_);
        detector_.save(out);
        reference_.save(out);
        out.put<std::uint8_t>(averages_.has_value());
        if (averages_) {
            averages_->profiles.save(out);
            averages_->velocities.save(out);
            averages_->restitution.save(out);
        }
        out.put<std::uint8_t>(watch_.has_value());
        if (watch_) watch_->save(out);
        out.put<std::uint64_t>(recorder_ ? recorder_->frames() : 0);
        out.put_string(manifest_.dump());
        out.tag("END.");
        return std::move(out.bytes());
    }

    void restore_rest() {
        ByteReader& in = *state_;
        try {
            loop_.load(in);
            in.expect_tag("RUNS");
            const auto start = in.get<std::uint8_t>("averaging start");
            if (start > 2) throw StateError("averaging start: unknown value");
            start_ = static_cast<AveragingStart>(start);
            t_avg0_ = in.get<double>("averaging start time");
            e_avg0_ = in.get<double>("averaging start energy");
            c_avg0_ = get_counters(in);
            detector_.load(in);
            reference_.load(in);
            if (in.get_bool("averages") != loop_.averaging)
                throw StateError("averages: present when not averaging, or missing");
            if (loop_.averaging) {
                make_averages();
                averages_->profiles.load(in);
                averages_->velocities.load(in);
                averages_->restitution.load(in);
            }
            if (in.get_bool("collision watch")) {
                watch_.emplace(world_, times_.tau, t_avg0_, c_avg0_.collisions);
                watch_->load(in);
            }
            const auto frames = in.get<std::uint64_t>("trajectory frames");
            manifest_ = nlohmann::json::parse(in.get_string("run.json"));
            in.expect_tag("END.");
            in.expect_end("the checkpoint");
            if ((run_.output.trajectory_every > 0) != (frames > 0))
                throw StateError("a trajectory where the run has none, or none where it has one");
            if (frames > 0) recorder_.emplace(out_dir_, run_.output.trajectory_every, run_, world_, frames);
        } catch (const StateError& e) {
            throw CheckpointError(std::string("the checkpoint's run state is unusable (") + e.what() + ")");
        } catch (const nlohmann::json::exception& e) {
            throw CheckpointError(std::string("the checkpoint's run.json is unusable (") + e.what() + ")");
        }
        nlohmann::json& resumed = manifest_["resumed"];
        if (!resumed.is_array()) resumed = nlohmann::json::array();
        resumed.push_back({{"utc", utc_now()}, {"time", world_.time()}, {"git_revision", kGitRevision}});
        manifest_["complete"] = false;
        manifest_["status"] = "running";
        write_json(path("run.json"), manifest_);
        if (loop_.averaging) {
            world_.add_observer(&averages_->profiles);
            world_.add_observer(&averages_->restitution);
        }
    }

    void write_checkpoint_now() {
        if (recorder_) recorder_->flush();  // the file holds the frames the checkpoint counts
        loop_.wall_before += progress_.elapsed() - session_start_;
        session_start_ = progress_.elapsed();
        CheckpointMeta meta;
        meta.version = kVersion;
        meta.revision = kGitRevision;
        meta.parameters_hash = run_parameters_hash(run_);
        meta.parameters_json = run_parameters_json(run_);
        meta.time = world_.time();
        meta.phase = loop_.averaging ? "averaging" : "equilibration";
        meta.recipe = ck_.recipe;
        write_checkpoint(path(kCheckpointFile), meta, state_bytes());
        checkpoint_written_ = true;
    }
    // At a sample boundary: the periodic checkpoint, when one is due.
    void maybe_checkpoint() {
        const double every = run_.output.checkpoint_every;
        if (every <= 0.0 || world_.time() < loop_.next_checkpoint) return;
        write_checkpoint_now();
        loop_.next_checkpoint = (std::floor(world_.time() / every) + 1.0) * every;
    }
    // Where a loop breaks off for a stop: the state as it is, before the partial results touch
    // anything. Only there: a stop seen anywhere else would save a state the loops do not re-enter.
    void checkpoint_for_stop() {
        if (stop_checkpointed_) return;
        write_checkpoint_now();
        stop_checkpointed_ = true;
    }

    // --- 1. equilibration: windows until the detector finds a steady state (or the cap, or a stop),
    // app/run/equilibration.hpp (shared with render --start steady).
    void equilibrate() {
        progress_.begin_phase();
        const EquilibrationContext context{run_,
                                           times_,
                                           world_,
                                           snap_,
                                           advance_,
                                           recorder_,
                                           [this] { return stopped(); },
                                           [this] {
                                               progress_.update("equilibrating", world_.time(),
                                                                world_.counters().collisions, -1.0);
                                               maybe_checkpoint();
                                           }};
        const AveragingStart end =
            vg::app::equilibrate(context, loop_.eq, loop_.interval, detector_, reference_);
        const bool cut = end == AveragingStart::Interrupted;  // broken off for a stop
        if (cut) checkpoint_for_stop();
        start_ = end;
        t_avg0_ = world_.time();
        c_avg0_ = world_.counters();
        manifest_["steady_state"] = steady_state_json(detector_, start_, t_avg0_, c_avg0_.collisions);
        e_avg0_ = world_.kinetic_energy();
        start_averaging(reference_.profiles(t_avg0_));
    }

    void make_averages() {
        averages_.emplace(Averages{obs::ProfileAccumulator(profile_config_),
                                   obs::VelocityPdfAccumulator(velocity_pdf_config(run_, world_, snap_)),
                                   obs::RestitutionAccumulator(restitution_config(run_))});
    }

    // From the end of equilibration: the accumulators, the first temperature field, the watch.
    void start_averaging(const obs::Profiles& reference) {
        make_averages();
        Averages& a = *averages_;
        a.profiles.start(t_avg0_);
        a.set_field(reference);
        world_.add_observer(&a.profiles);
        world_.add_observer(&a.restitution);
        if (!by_time()) watch_.emplace(world_, times_.tau, t_avg0_, c_avg0_.collisions);
        loop_.averaging = true;
        loop_.blocks_done = 0;
        loop_.interval.open = false;
    }

    // --- 2. averaging: sample every sample_interval for average.time (or average.collisions), in
    // average.blocks blocks.
    void average() {
        Averages& a = *averages_;
        progress_.begin_phase();
        bool cut = false;  // broken off for a stop
        while (more_to_average()) {
            if (!loop_.interval.open) {
                if ((cut = stopped())) break;
                loop_.interval.target = next_sample_time();
                loop_.interval.open = true;
            }
            if ((cut = !advance_recording(recorder_, advance_, world_, loop_.interval.target))) break;
            loop_.interval.open = false;
            if (watch_) watch_->check(world_, run_.average.collisions, [this] { progress_.finish(); });
            world_.fill_snapshot(snap_);
            a.profiles.sample(snap_);
            a.velocities.sample(snap_);
            const double f = std::min(fraction_done(), 1.0);
            // Close a block when the run has passed its end.
            const int blocks = run_.average.blocks;
            if (loop_.blocks_done < blocks - 1 && f >= static_cast<double>(loop_.blocks_done + 1) / blocks) {
                a.profiles.end_block(world_.time());
                a.velocities.end_block();
                ++loop_.blocks_done;
                a.set_field(a.profiles.profiles(world_.time()));
            }
            progress_.update("averaging", world_.time(), world_.counters().collisions, f);
            maybe_checkpoint();
        }
        if (cut) checkpoint_for_stop();
        finished_ = !cut;
        if (!cut) {
            a.profiles.end_block(world_.time());
            a.velocities.end_block();
        }
        world_.remove_observer(&a.profiles);
        world_.remove_observer(&a.restitution);
        progress_.update(cut ? "interrupted" : "done", world_.time(), world_.counters().collisions,
                         std::min(fraction_done(), 1.0), true);
        progress_.finish();
    }

    bool by_time() const { return run_.average.time > 0.0; }
    double fraction_done() const {
        return by_time() ? (world_.time() - t_avg0_) / run_.average.time
                         : static_cast<double>(world_.counters().collisions - c_avg0_.collisions) /
                               static_cast<double>(run_.average.collisions);
    }
    // (By time, the loop tests the clock itself: the fraction may round to just below 1 at the end.)
    bool more_to_average() const {
        return by_time() ? world_.time() < t_avg0_ + run_.average.time : fraction_done() < 1.0;
    }
    double next_sample_time() {
        const double dt = times_.sample_interval;
        const double t_next =
            by_time() ? std::min(world_.time() + dt, t_avg0_ + run_.average.time) : world_.time() + dt;
        if (!(t_next > world_.time())) {
            progress_.finish();
            throw std::runtime_error("averaging stopped at t = " + fixed(world_.time(), 6) +
                                     ": the sample interval " + fixed(dt, 6) +
                                     " no longer advances the clock; raise average.sample_interval");
        }
        return t_next;
    }

    // --- 3. results: profiles.csv, distributions/*.csv, summary.json, the finished run.json. All
    // are computed before the first is written, so a write that fails (a full disk) still hands the
    // summary to the caller (ResultsNotWritten).
    RunOutcome write_results() {
        RunOutcome outcome;
        // Complete when averaging ran to its end: a signal that comes while the files are being
        // written stops nothing more.
        outcome.complete = finished_;
        outcome.signal = finished_ ? 0 : signals_.signal();
        outcome.averaging_start = start_;
        const double t_end = world_.time();
        if (recorder_) recorder_->finish();  // its frames are complete, whether the run is or not
        outcome.warnings = run_warnings(detector_, start_, t_avg0_, e_avg0_, world_.kinetic_energy());
        const double per_disk_rate = 2.0 *
                                     static_cast<double>(world_.counters().collisions - c_avg0_.collisions) /
                                     (static_cast<double>(world_.size()) * (t_end - t_avg0_));
        const DrivingDef& drive = world_.definition().driving;
        if (const std::string w =
                driving_warning(drive.kind != Driving::None, drive.kick_rate, per_disk_rate);
            !w.empty())
            outcome.warnings.push_back(w);
        Averages& a = *averages_;
        const obs::Profiles prof = a.profiles.profiles(t_end);
        // The velocity moments are rescaled by the field in effect when the tables are made: the final
        // profile of the whole averaging window (the histograms keep the running field they were binned
        // with).
        a.velocities.set_field(obs::temperature_field(prof));
        const std::string profiles_text =
            profiles_csv(prof, profiles_notes(run_, prof, times_.sample_interval, outcome.complete));
        const std::vector<obs::PdfTable> tables = distribution_tables(a);

        const RunAverages averages{a.profiles,
                                   prof,
                                   t_end,
                                   a.restitution,
                                   tables.front(),
                                   energy_flows(t_end, kNaN, c_avg0_, world_.counters()),
                                   !is_periodic_y(world_.definition())};
        outcome.summary = summary_json(run_, averages, outcome.complete);
        outcome.summary["warnings"] = outcome.warnings;
        finish_manifest(manifest_, world_.counters(), c_avg0_, t_avg0_, t_end, prof,
                        loop_.wall_before + progress_.elapsed() - session_start_, outcome.complete,
                        outcome.signal);
        outcome.manifest = manifest_;
        try {
            write_file_atomic(path("profiles.csv"), profiles_text);
            const fs::path dist = fs::path(out_dir_) / "distributions";
            fs::create_directories(dist);
            for (const obs::PdfTable& t : tables)
                write_file_atomic((dist / (t.name + ".csv")).string(), pdf_csv(t));
            write_json(path("summary.json"), outcome.summary);
            write_json(path("run.json"), manifest_);  // last: "complete" only once everything is written
        } catch (const std::exception& e) {
            throw ResultsNotWritten(e.what(), std::move(outcome));
        }
        std::error_code ec;
        if (outcome.complete)
            fs::remove(path(kCheckpointFile), ec);  // a finished run has nothing to resume
        else if (checkpoint_written_)
            outcome.checkpoint = path(kCheckpointFile);
        return outcome;
    }

    // The tables of distributions/, the bulk P(c_x) first (its moments go into the summary).
    static std::vector<obs::PdfTable> distribution_tables(const Averages& a) {
        return {a.velocities.cx(),
                a.velocities.cx_slices(),
                a.velocities.cy_slices(),
                a.velocities.omega(),
                a.restitution.alpha1d(),
                a.restitution.alpha1d_tail(),
                a.restitution.alpha1d_given_gx(),
                a.restitution.beta()};
    }

    const StopSignal& signals_;  // this run's, or shared by the runs of a sweep
    const RunFile& run_;
    const std::string out_dir_;
    const RunCheckpointing& ck_;
    Progress progress_;
    std::optional<ByteReader> state_;  // the checkpoint being resumed, read past the World
    World world_;
    Snapshot snap_;
    const RunTimes times_;
    nlohmann::json manifest_;
    // Sample intervals are advanced in pieces of bounded work so a stop is seen within a second at any N.
    InterruptibleAdvance advance_;
    std::optional<TrajectoryRecorder> recorder_;  // --trajectory-every: stops at each frame on the way
    const obs::ProfileConfig profile_config_;
    obs::SteadyStateDetector detector_;
    obs::ProfileAccumulator reference_;  // the equilibration window's profile: the first temperature field
    AveragingStart start_ = AveragingStart::MaxTime;
    double t_avg0_ = 0.0;  // where averaging began
    double e_avg0_ = 0.0;  // the kinetic energy then
    Counters c_avg0_{};
    std::optional<Averages> averages_;
    std::optional<CollisionWatch> watch_;  // averaging by collisions
    LoopState loop_;
    double session_start_ = 0.0;  // progress_.elapsed() when the time in loop_.wall_before ends
    bool checkpoint_written_ = false, stop_checkpointed_ = false;
    bool finished_ = false;  // averaging ran to its end
};

}  // namespace

RunOutcome run_steps(const RunFile& run, const std::string& out_dir, std::ostream* progress,
                     bool progress_is_terminal, const std::string& started, const StopSignal& signals,
                     const RunCheckpointing& checkpointing) {
    return RunSteps(run, out_dir, progress, progress_is_terminal, started, signals, checkpointing).execute();
}

}  // namespace vg::app
