// `vibrogas run`: equilibrate, average, write the observables (see run_command.hpp).
#include "app/run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/interruptible_advance.hpp"
#include "app/make_world.hpp"
#include "app/observable_configs.hpp"
#include "app/output_files.hpp"
#include "app/run_manifest.hpp"
#include "app/run_progress.hpp"
#include "app/run_summary.hpp"
#include "app/run_times.hpp"
#include "app/stop_signal.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/observables/restitution.hpp"
#include "engine/observables/steady_state.hpp"
#include "engine/observables/velocity_pdfs.hpp"
#include "engine/world.hpp"

namespace vg::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

RunOutcome run_steps(const RunFile& run, const std::string& out_dir, std::ostream* progress_out,
                     bool progress_is_terminal, const std::string& started) {
    namespace fs = std::filesystem;
    const StopSignal signals;
    RunOutcome outcome;
    Progress progress(progress_out, run.output.progress, progress_is_terminal, run.output.progress_interval);

    World world = make_world(run.world);
    const WorldDef& resolved = world.definition();
    Snapshot snap = world.snapshot();

    const RunTimes times = run_times(run, resolved);
    const double tau = times.tau, dt = times.sample_interval, window = times.window,
                 max_time = times.max_time;

    nlohmann::json manifest = manifest_at_start(run, world, times, started);
    write_json((fs::path(out_dir) / "run.json").string(), manifest);

    auto stopped = [&signals] { return signals.requested(); };
    // Sample intervals are advanced in pieces of bounded work so a stop is seen within a second at any N.
    InterruptibleAdvance advance(stopped, first_piece(world));

    // --- 1. equilibration ----------------------------------------------------------------------
    const obs::ProfileConfig pcfg = profile_config(run, world, snap);
    obs::ProfileAccumulator reference(pcfg);
    obs::SteadyStateDetector detector(run.steady.windows, run.steady.tolerance);
    AveragingStart start = AveragingStart::MaxTime;
    progress.begin_phase();
    while (!stopped()) {
        const double t0 = world.time();
        const Counters c0 = world.counters();
        reference.start(t0);
        double e_sum = 0.0;
        int e_n = 0;
        // The last window ends at the cap: a steady.max_time shorter than a window is the time asked for.
        const double t_end = std::min(t0 + window, std::max(max_time, t0 + dt));
        while (world.time() < t_end && !stopped()) {
            if (!advance.to(world, std::min(world.time() + dt, t_end))) break;
            world.fill_snapshot(snap);
            reference.sample(snap);
            e_sum += world.kinetic_energy();
            ++e_n;
            progress.update("equilibrating", world.time(), world.counters().collisions, -1.0);
        }
        if (stopped()) break;  // a window cut short is no window (and may hold no sample at all)
        detector.add(energy_flows(world.time(), e_sum / std::max(e_n, 1), c0, world.counters()));
        if (detector.steady() && world.time() >= run.steady.min_time) {
            start = AveragingStart::Steady;
            break;
        }
        if (world.time() >= max_time) break;
    }
    const double t_avg0 = world.time();
    const Counters c_avg0 = world.counters();
    if (stopped() && start != AveragingStart::Steady) start = AveragingStart::Interrupted;
    manifest["steady_state"] = steady_state_json(detector, start, t_avg0, c_avg0.collisions);

    // --- 2. averaging ----------------------------------------------------------------------------
    obs::ProfileAccumulator profiles(pcfg);
    profiles.start(t_avg0);
    const obs::VelocityPdfConfig vcfg = velocity_pdf_config(run, world, snap);
    obs::VelocityPdfAccumulator velocities(vcfg);
    const obs::RestitutionConfig rcfg = restitution_config(run);
    obs::RestitutionAccumulator restitution(rcfg);
    {
        const obs::TemperatureField field = obs::temperature_field(reference.profiles(t_avg0));
        velocities.set_field(field);
        restitution.set_field(field);
    }
    world.add_observer(&profiles);
    world.add_observer(&restitution);

    const bool by_time = run.average.time > 0.0;
    const double t_stop = t_avg0 + run.average.time;
    const int blocks = run.average.blocks;
    int blocks_done = 0;
    auto fraction_done = [&] {
        return by_time ? (world.time() - t_avg0) / run.average.time
                       : static_cast<double>(world.counters().collisions - c_avg0.collisions) /
                             static_cast<double>(run.average.collisions);
    };
    progress.begin_phase();
    // (By time, the loop tests the clock itself: the fraction may round to just below 1 at t_stop.)
    auto more = [&] { return by_time ? world.time() < t_stop : fraction_done() < 1.0; };
    // Averaging by collisions ends only if disks collide. A gas whose disks no longer meet (one or two
    // disks on paths that never cross, between elastic walls) would run for ever, so the run stops
    // (exit 1) after 1000 mean times between pair collisions without one: the longer of the estimate
    // 2 tau / N and the time per collision measured while equilibrating. A Poisson process goes that
    // long without an event with probability e^-1000.
    double collision_gap_cap = 0.0;
    if (!by_time) {
        const double n_disks = static_cast<double>(world.size());
        double per_collision = 2.0 * tau / n_disks;
        if (c_avg0.collisions > 0)
            per_collision = std::max(per_collision, t_avg0 / static_cast<double>(c_avg0.collisions));
        collision_gap_cap = 1000.0 * per_collision;
    }
    double last_collision_time = world.time();
    std::uint64_t last_collisions = world.counters().collisions;
    while (!stopped() && more()) {
        const double t_next = by_time ? std::min(world.time() + dt, t_stop) : world.time() + dt;
        if (!(t_next > world.time())) {
            progress.finish();
            throw std::runtime_error("averaging stopped at t = " + std::to_string(world.time()) +
                                     ": the sample interval " + std::to_string(dt) +
                                     " no longer advances the clock; raise average.sample_interval");
        }
        if (!advance.to(world, t_next)) break;  // stopped between two sampling times
        if (!by_time) {
            if (world.counters().collisions != last_collisions) {
                last_collisions = world.counters().collisions;
                last_collision_time = world.time();
            } else if (world.time() - last_collision_time > collision_gap_cap) {
                std::ostringstream m;
                m << "averaging by collisions stopped at t = " << world.time()
                  << ": no pair collision in the last " << world.time() - last_collision_time
                  << " time units (1000 mean times between collisions), "
                  << (world.counters().collisions - c_avg0.collisions) << " of " << run.average.collisions
                  << " collisions done; the disks do not meet: average by time (average.time), or add disks";
                progress.finish();
                throw std::runtime_error(m.str());
            }
        }
        world.fill_snapshot(snap);
        profiles.sample(snap);
        velocities.sample(snap);
        const double f = std::min(fraction_done(), 1.0);
        // Close a block when the run has passed its end; refresh the rescaling field from the
        // profile measured so far.
        if (blocks_done < blocks - 1 && f >= static_cast<double>(blocks_done + 1) / blocks) {
            profiles.end_block(world.time());
            ++blocks_done;
            const obs::TemperatureField field = obs::temperature_field(profiles.profiles(world.time()));
            velocities.set_field(field);
            restitution.set_field(field);
        }
        progress.update("averaging", world.time(), world.counters().collisions, f);
    }
    if (!stopped()) profiles.end_block(world.time());
    world.remove_observer(&profiles);
    world.remove_observer(&restitution);
    progress.update(stopped() ? "interrupted" : "done", world.time(), world.counters().collisions,
                    std::min(fraction_done(), 1.0), true);
    progress.finish();
    outcome.signal = signals.signal();
    outcome.averaging_start = start;
    outcome.complete = !signals.requested();
    const double t_end = world.time();

    // --- 3. results --------------------------------------------------------------------------------
    const obs::Profiles prof = profiles.profiles(t_end);
    // The velocity moments are rescaled by the field in effect when the tables are made: the final
    // profile of the whole averaging window (the histograms keep the running field they were binned with).
    velocities.set_field(obs::temperature_field(prof));
    write_file_atomic((fs::path(out_dir) / "profiles.csv").string(),
                      profiles_csv(prof, profiles_notes(run, prof, dt, outcome.complete)));

    const fs::path dist = fs::path(out_dir) / "distributions";
    fs::create_directories(dist);
    const obs::PdfTable cx = velocities.cx();
    for (const obs::PdfTable& t :
         {cx, velocities.cx_slices(), velocities.cy_slices(), velocities.omega(), restitution.alpha1d(),
          restitution.alpha1d_tail(), restitution.alpha1d_given_gx(), restitution.beta()}) {
        write_file_atomic((dist / (t.name + ".csv")).string(), pdf_csv(t));
    }

    const RunAverages averages{profiles,
                               prof,
                               t_end,
                               restitution,
                               cx,
                               energy_flows(t_end, kNaN, c_avg0, world.counters()),
                               !is_periodic_y(resolved)};
    const nlohmann::json summary = summary_json(run, averages, outcome.complete);
    write_json((fs::path(out_dir) / "summary.json").string(), summary);

    finish_manifest(manifest, world.counters(), c_avg0, t_avg0, t_end, prof, progress.elapsed(),
                    outcome.complete, outcome.signal);
    write_json((fs::path(out_dir) / "run.json").string(), manifest);
    outcome.manifest = manifest;
    outcome.summary = summary;
    return outcome;
}

}  // namespace

RunOutcome execute_run(const RunFile& run, const std::string& out_dir, std::ostream* progress_out,
                       bool progress_is_terminal) {
    const std::string started = utc_now();
    try {
        return run_steps(run, out_dir, progress_out, progress_is_terminal, started);
    } catch (const std::exception& e) {
        mark_failed(out_dir, started, e.what());
        throw;
    }
}

namespace {

int run_main(const RunOptions& o) {
    const RunFile run = load_with_flags(o);
    prepare_output_dir(run.output.dir);
    const RunOutcome r = execute_run(run, run.output.dir, &std::cerr, ::isatty(STDERR_FILENO) != 0);
    const auto& s = r.summary;
    auto show = [](const nlohmann::json& j) {
        std::ostringstream o2;
        if (j.is_number())
            o2 << std::setprecision(4) << j.get<double>();
        else
            o2 << j.dump();
        return o2.str();
    };
    std::cout << "vibrogas run: " << (r.complete ? "complete" : "INTERRUPTED") << ", files in "
              << run.output.dir << '\n'
              << "  averaging from t = " << show(r.manifest["averaging"]["began_at_time"]) << " for "
              << show(r.manifest["averaging"]["time"]) << " (" << r.manifest["averaging"]["collisions"]
              << " collisions, " << show(r.manifest["collisions_per_second"]) << " collisions/s)\n"
              << "  mid-cell T = " << show(s["mid_cell"]["T"]["value"])
              << ", A = " << show(s["anisotropy_plateau"]["value"]) << ", xi_m = " << show(s["xi_m"]) << '\n'
              << "  P_yy measured = " << show(s["P_yy"]["measured_mean"]) << " (flatness "
              << show(s["P_yy_flatness"]) << "), walls "
              << (s["P_yy"]["wall_bottom"].is_null() ? std::string("none (periodic)")
                                                     : show(s["P_yy"]["wall_bottom"]["value"]) + " / " +
                                                           show(s["P_yy"]["wall_top"]["value"]))
              << ", eq. (4)/(7) with Ty max deviation " << show(s["P_yy"]["eos_yy_max_rel_dev"]) << '\n'
              << "  alpha_1d tail exponent = " << show(s["alpha1d_tail_exponent"])
              << ", energy balance residual " << show(s["energy_balance_residual"]) << '\n';
    if (s.contains("gamma")) {
        std::cout << "  gamma = " << show(s["gamma"]["value"])
                  << ", gamma_x = " << show(s["gamma_x"]["value"])
                  << ", gamma_y = " << show(s["gamma_y"]["value"])
                  << ", gamma_r = " << show(s["gamma_r"]["value"]) << '\n';
    }
    // The manifest records it, but a summary that looks like every other one hid it.
    if (r.averaging_start == AveragingStart::MaxTime) {
        std::cout << "  WARNING: no steady state was found before the equilibration cap (t = "
                  << show(r.manifest["averaging"]["began_at_time"])
                  << "): the averages may still drift; raise steady.max_time or steady.tolerance, or "
                     "check the energy balance in run.json\n";
    }
    return r.complete ? kExitOk : 128 + r.signal;
}

}  // namespace

void add_run_command(CLI::App& cli, int& exit_code) {
    auto opts = std::make_shared<RunOptions>();
    CLI::App* sub =
        cli.add_subcommand("run", "Run to a steady state, average, write profiles and distributions");
    sub->add_option("runfile", opts->run_file, "run file (TOML), e.g. assets/presets/default.toml")
        ->required();
    sub->add_option("--out", opts->out, "output folder (default: [output] dir of the run file)");
    sub->add_option("--set", opts->sets,
                    "override a run-file key, e.g. --set walls.kind=thermal (repeatable)");
    // --n and --seed are checked on the text (CLI11's own range message prints 300 digits, and a
    // seed above 2^63 - 1 cannot be written in a run file, whose integers are TOML's int64).
    auto whole = [](std::uint64_t lo, std::uint64_t hi, std::string what) {
        return CLI::Validator(
            [lo, hi, what](std::string& text) -> std::string {
                std::uint64_t v = 0;
                const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
                if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi) {
                    return "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                           " (" + what + "), got " + text;
                }
                return "";
            },
            "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    };
    sub->add_option("--seed", opts->seed, "random seed")
        ->check(whole(0, static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()),
                      "2^63 - 1, the largest integer a run file holds"));
    sub->add_option("--n", opts->n, "total number of particles (the run file's composition, scaled)")
        ->check(whole(1, std::uint64_t{1} << 31, "the engine's limit is 2^31 disks"));
    sub->add_option("--eta0", opts->eta0, "mean packing fraction (box from eta0 and aspect)");
    sub->add_option("--alpha", opts->alpha, "normal restitution for every pair");
    sub->add_option("--average-time", opts->average_time, "simulated averaging time");
    sub->add_option("--bins", opts->bins, "number of y slices of the profiles");
    sub->callback([opts, &exit_code] { exit_code = run_main(*opts); });
}

}  // namespace vg::app
