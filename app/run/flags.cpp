// `vibrogas run`'s flags (see app/run/flags.hpp).
#include "app/run/flags.hpp"

#include "app/cli_errors.hpp"
#include "app/number_format.hpp"
#include "app/run/times.hpp"

namespace vg::app {

RunFile load_with_flags(const RunOptions& o) {
    const auto num = toml_float;
    LoadOptions lo;
    auto flag = [&](const std::string& name, const std::string& value, std::vector<std::string> sets) {
        lo.flags.push_back({name + " " + value, std::move(sets)});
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
    lo.n_total = o.n;  // scales the run file's composition (see LoadOptions)
    lo.require_steady_state = true;
    RunFile run = load_run_file(o.run_file, o.sets, lo);
    if (!o.out.empty()) run.output.dir = o.out;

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

}  // namespace vg::app
