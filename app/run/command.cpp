// `vibrogas run`: equilibrate, average, write the observables (see app/run/command.hpp).
#include "app/run/command.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/folder_lock.hpp"
#include "app/interruptible_advance.hpp"
#include "app/make_world.hpp"
#include "app/number_format.hpp"
#include "app/observable_configs.hpp"
#include "app/output_files.hpp"
#include "app/resource_limits.hpp"
#include "app/run/manifest.hpp"
#include "app/run/progress.hpp"
#include "app/run/run_steps.hpp"
#include "app/run/staged_run.hpp"
#include "app/run/summary.hpp"
#include "app/run/times.hpp"
#include "app/run/warnings.hpp"
#include "app/stop_signal.hpp"
#include "app/trajectory/trajectory_recorder.hpp"
#include "engine/observables/block_average.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/observables/restitution.hpp"
#include "engine/observables/steady_state.hpp"
#include "engine/observables/velocity_pdfs.hpp"
#include "engine/world.hpp"

namespace vg::app {
namespace {

namespace fs = std::filesystem;

// When the run now resumed in out_dir began (its run.json), if that can be read.
std::optional<std::string> resumed_run_started(const std::string& out_dir) {
    try {
        std::ifstream in(fs::path(out_dir) / "run.json");
        const nlohmann::json manifest = nlohmann::json::parse(in);
        return manifest.at("started_utc").get<std::string>();
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

}  // namespace

RunOutcome execute_run(const RunFile& run, const std::string& out_dir, std::ostream* progress_out,
                       bool progress_is_terminal, const StopSignal* stop, const RunCheckpointing& ck) {
    // A resumed run is the run that started then: its failure is marked in that run's run.json.
    const std::string from = ck.resume_from.empty() ? out_dir : ck.resume_from;
    std::string started = utc_now();
    if (ck.resume) started = resumed_run_started(from).value_or(started);
    // The run writes into a staging folder, published as one set (app/run/staged_run.hpp); a
    // resumed run starts from a copy of the stopped run's files, which stay until it publishes.
    StagedRun staged(out_dir);
    const std::string into = staged.staging().string();
    try {
        if (ck.resume) staged.continue_from(from);
        RunOutcome r =
            stop != nullptr
                ? run_steps(run, into, progress_out, progress_is_terminal, started, *stop, ck)
                : [&] {
                      const StopSignal own;
                      return run_steps(run, into, progress_out, progress_is_terminal, started, own, ck);
                  }();
        r.files_in = staged.publish(r.complete).string();
        if (!r.checkpoint.empty()) r.checkpoint = (fs::path(r.files_in) / kCheckpointFile).string();
        return r;
    } catch (const StoppedAtStart&) {
        throw;  // nothing of this run was written (the staging folder goes)
    } catch (const CheckpointError&) {
        throw;  // bad input: the stopped run's files stay as they are
    } catch (const ResultsNotWritten& e) {
        // Partial results go (freeing the space a full disk needs for the failed run.json).
        staged.drop_results();
        if (mark_failed(into, started, e.what())) staged.publish_failed();
        throw ResultsNotWritten(
            "results not written: " + std::string(e.what()) + "; " + out_dir + " keeps its earlier files",
            e.outcome);
    } catch (const std::exception& e) {
        if (mark_failed(into, started, e.what())) staged.publish_failed();
        throw;
    }
}

namespace {

// A finite number with 4 significant digits, anything else (null, an integer) as JSON.
std::string show(const nlohmann::json& j) {
    return j.is_number() ? significant(j.get<double>(), 4) : j.dump();
}

// "value +- error" (the error as its block averages give it; without one when there is none).
std::string show(const nlohmann::json& value, const nlohmann::json& error) {
    if (!error.is_number()) return show(value);
    return show(value) + " +- " + significant(error.get<double>(), 2);
}

// The few numbers a user looks at first, on stdout (the files hold everything).
void print_summary(const RunOutcome& r) {
    const auto& s = r.summary;
    const auto& averaging = r.manifest["averaging"];
    if (r.files_in.empty())
        std::cout << "vibrogas run: FAILED, results not written (below is all that is left of them)\n";
    else
        std::cout << "vibrogas run: " << (r.complete ? "complete" : "INTERRUPTED") << ", files in "
                  << r.files_in << '\n';
    std::cout << "  averaging from t = " << show(averaging["began_at_time"]) << " for "
              << show(averaging["time"]) << " (" << averaging["collisions"] << " collisions, "
              << show(r.manifest["collisions_per_second"]) << " collisions/s)\n"
              << "  mid-cell T = " << show(s["mid_cell"]["T"]["value"], s["mid_cell"]["T"]["error"])
              << ", A = " << show(s["anisotropy_plateau"]["value"]) << ", xi_m = "
              << (s["xi_m"].is_null() ? std::string("none (periodic box: no eq. (8) fit)") : show(s["xi_m"]))
              << '\n'
              << "  P_yy measured = " << show(s["P_yy"]["measured_mean"]) << " (flatness "
              << show(s["P_yy_flatness"]) << "), walls "
              << (s["P_yy"]["wall_bottom"].is_null() ? std::string("none (periodic)")
                                                     : show(s["P_yy"]["wall_bottom"]["value"]) + " / " +
                                                           show(s["P_yy"]["wall_top"]["value"]))
              << ", eq. (4)/(7) with Ty max deviation " << show(s["P_yy"]["eos_yy_max_rel_dev"]) << '\n'
              << "  bulk P(c_x): a2 = " << show(s["cx_bulk"]["a2"], s["cx_bulk"]["a2_error"])
              << ", kurtosis = " << show(s["cx_bulk"]["kurtosis"], s["cx_bulk"]["kurtosis_error"]) << '\n'
              << "  alpha_1d tail exponent = " << show(s["alpha1d_tail_exponent"])
              << ", energy balance residual " << show(s["energy_balance_residual"]) << '\n';
    if (s.contains("gamma")) {
        std::cout << "  gamma = " << show(s["gamma"]["value"])
                  << ", gamma_x = " << show(s["gamma_x"]["value"])
                  << ", gamma_y = " << show(s["gamma_y"]["value"])
                  << ", gamma_r = " << show(s["gamma_r"]["value"]) << '\n';
    }
    // The manifest records them, but a summary that looks like every other one hid them.
    for (const std::string& w : r.warnings) std::cout << "  WARNING: " << w << '\n';
}

int run_main(const RunOptions& o) {
    RunCheckpointing ck;
    ck.recipe = make_recipe(o);  // the run file's text as read now, for `vibrogas resume`
    ck.stop_at = o.stop_at;
    const RunFile run = load_recipe(*ck.recipe);
    require_simulable(run, memory_available_to_process());
    const FolderLock lock(run.output.dir, "run");  // a second command into this folder is refused
    remove_stale_temporaries(run.output.dir);
    prepare_output_dir(run.output.dir);
    if (run.output.trajectory_every > 0)
        check_trajectory_request(run.output.trajectory_every, HUGE_VAL, run.output.dir);
    RunOutcome r;
    try {
        r = execute_run(run, run.output.dir, &std::cerr, ::isatty(STDERR_FILENO) != 0, nullptr, ck);
    } catch (const StoppedAtStart& e) {
        print_error(e.what());
        return 128 + e.signal;
    } catch (const ResultsNotWritten& e) {
        print_summary(e.outcome);  // computed: on stdout, so the result is not lost
        print_error(e.what());
        return kExitRunFailed;
    }
    return report_run(run, r);
}

}  // namespace

void add_stop_at_flag(CLI::App* sub, std::optional<double>& stop_at) {
    sub->add_option("--stop-at", stop_at,
                    "stop once the simulated clock reaches T, as SIGTERM would: write the checkpoint and the "
                    "results so far, exit 3 (continue with `vibrogas resume DIR`)");
}

int report_run(const RunFile& run, const RunOutcome& r) {
    print_summary(r);
    if (!r.checkpoint.empty()) {
        std::cout << "  checkpoint: " << r.checkpoint << " (continue with: vibrogas resume " << run.output.dir
                  << ")\n";
    }
    if (r.complete) return kExitOk;
    return r.signal != 0 ? 128 + r.signal : kExitStopped;
}

void add_run_command(CLI::App& cli, int& exit_code) {
    auto opts = std::make_shared<RunOptions>();
    CLI::App* sub =
        cli.add_subcommand("run", "Run to a steady state, average, write profiles and distributions");
    sub->add_option("runfile", opts->run_file,
                    "run file (TOML), or a preset's name (`vibrogas presets` lists them), e.g. default")
        ->required();
    sub->add_option("--out", opts->out, "output folder (default: [output] dir of the run file)");
    add_run_file_flags(sub, *opts);
    sub->add_option("--trajectory-every", opts->trajectory_every,
                    "write DIR/trajectory.h5 (H5MD): the disks every DT of simulated time from t = 0, as "
                    "float32 (output.trajectory_precision = \"double\" for float64)");
    add_stop_at_flag(sub, opts->stop_at);
    sub->callback([opts, sub, &exit_code] {
        opts->out_given = sub->count("--out") > 0;
        exit_code = run_main(*opts);
    });
}

}  // namespace vg::app
