// `vibrogas run`'s flags (see app/run/flags.hpp).
#include "app/run/flags.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <limits>

#include "app/cli_errors.hpp"
#include "app/number_format.hpp"
#include "app/preset_search.hpp"
#include "app/run/times.hpp"

namespace vg::app {

std::vector<FlagOverride> flag_overrides(const RunOptions& o) {
    const auto num = toml_float;
    std::vector<FlagOverride> flags;
    auto flag = [&](const std::string& name, const std::string& value, std::vector<std::string> sets) {
        flags.push_back({name + " " + value, std::move(sets)});
    };
    // A flag beside a --set that overrides what it stands for cannot both be honoured: --eta0 with
    // --set box.lx gave the box of lx/ly and dropped eta0 without a word.
    auto refuse_beside = [&](const char* name, bool given, std::vector<std::string> keys) {
        if (!given) return;
        for (const auto& a : o.sets)
            for (const auto& k : keys)
                if (assignment_key(a) == k)
                    throw UsageError(std::string(name) + " and --set " + k +
                                     " both set the box size: give one of them (--eta0 derives lx and ly "
                                     "from the packing fraction)");
    };
    refuse_beside("--eta0", o.eta0.has_value(), {"box.lx", "box.ly"});
    if (o.out_given && o.out.empty()) throw UsageError("--out is empty: give an output folder");
    if (o.seed) flag("--seed", std::to_string(*o.seed), {"seed=" + std::to_string(*o.seed)});
    if (o.eta0) flag("--eta0", num(*o.eta0), {"box.eta0=" + num(*o.eta0), "box.lx=0.0", "box.ly=0.0"});
    if (o.alpha) flag("--alpha", num(*o.alpha), {"restitution.alpha=" + num(*o.alpha)});
    if (o.average_time) {
        flag("--average-time", num(*o.average_time),
             {"average.time=" + num(*o.average_time), "average.collisions=0"});
    }
    if (o.bins) flag("--bins", std::to_string(*o.bins), {"observables.bins=" + std::to_string(*o.bins)});
    return flags;
}

LoadOptions flag_load_options(const RunOptions& o) {
    LoadOptions lo;
    lo.flags = flag_overrides(o);
    lo.flags.insert(lo.flags.end(), o.more_flags.begin(), o.more_flags.end());
    lo.n_total = o.n;  // scales the run file's composition (see LoadOptions)
    return lo;
}

RunFile load_with_flags(const RunOptions& o) {
    LoadOptions lo = flag_load_options(o);
    lo.require_steady_state = true;
    RunFile run = o.run_file_text ? parse_run_file(*o.run_file_text, o.run_file, o.sets, lo)
                                  : load_run_file(find_run_file(o.run_file), o.sets, lo);
    if (!o.out.empty()) run.output.dir = o.out;
    if (o.trajectory_every) run.output.trajectory_every = *o.trajectory_every;
    if (o.checkpoint_every) {
        if (!(*o.checkpoint_every > 0.0) || !std::isfinite(*o.checkpoint_every))
            throw UsageError("--checkpoint-every must be a positive simulated time, got " +
                             significant(*o.checkpoint_every, 6));
        run.output.checkpoint_every = *o.checkpoint_every;
    }

    // Where a run-control key was set, for the messages below (the run file has the rest).
    auto origin = [&](const std::string& key) {
        for (const auto& a : o.sets)
            if (assignment_key(a) == key) return "--set " + key;
        return run.path + ": key '" + key + "'";
    };
    const WorldDef resolved = resolve(run.world);
    const std::size_t n = resolved.n_total;  // the sum of the resolved counts
    if (run.average.time == 0.0 && n < 2) {
        throw UsageError(origin("average.collisions") +
                         ": averaging by pair collisions needs at least 2 disks (N = " + std::to_string(n) +
                         " has none); average by time (average.time > 0) instead");
    }
    // The sample interval and the equilibration window must advance the clock and keep the number of
    // steps finite: at time t a double resolves steps of about 2e-16 t, so t + dt == t for dt = 1e-14
    // at t ~ 100 and the loops never end. At least 1e-8 of the longest time the run reaches
    // (equilibration cap + one window + averaging time) is 10^7 rounding steps of the clock and at
    // most 10^8 samples or windows. The derived values (a quarter and 50 mean free times) are
    // proportionate to the collisions and not checked.
    const RunTimes times = run_times(run, resolved);
    const double tau = times.tau;
    const double length = times.max_time + times.window + run.average.time;
    const double least = 1e-8 * length;
    auto require_step = [&](const char* key, double value, double derived, const char* derived_as) {
        if (value == 0.0 || value >= least) return;
        throw UsageError(origin(key) + ": " + significant(value, 6) +
                         " is too small for a run reaching t = " + significant(length, 3) +
                         " (at most 1e8 steps, and the clock must advance); give at least " +
                         significant(least, 3) + ", or 0 for " + derived_as + " (" + significant(derived, 3) +
                         ")");
    };
    require_step("average.sample_interval", run.average.sample_interval, 0.25 * tau,
                 "a quarter of the mean free time");
    require_step("steady.window_time", run.steady.window_time, 50.0 * tau, "50 mean free times");
    return run;
}

void add_world_flags(CLI::App& command, RunOptions& o) {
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
    command.add_option("--seed", o.seed, "random seed")
        ->check(whole(0, static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()),
                      "2^63 - 1, the largest integer a run file holds"));
    command.add_option("--n", o.n, "total number of particles (the run file's composition, scaled)")
        ->check(whole(1, std::uint64_t{1} << 31, "the engine's limit is 2^31 disks"));
    command.add_option("--eta0", o.eta0, "mean packing fraction (box from eta0 and aspect)");
    command.add_option("--alpha", o.alpha, "normal restitution for every pair");
}

void add_run_file_flags(CLI::App* sub, RunOptions& o) {
    sub->add_option("--set", o.sets, "override a run-file key, e.g. --set walls.kind=thermal (repeatable)");
    add_world_flags(*sub, o);
    sub->add_option("--average-time", o.average_time, "simulated averaging time");
    sub->add_option("--bins", o.bins, "number of y slices of the profiles");
    sub->add_option("--checkpoint-every", o.checkpoint_every,
                    "write DIR/checkpoint.vgck (the complete state, for `vibrogas resume DIR`) every DT of "
                    "simulated time, at the first sample after each multiple of DT; a stop by SIGINT or "
                    "SIGTERM always writes one");
}

}  // namespace vg::app
