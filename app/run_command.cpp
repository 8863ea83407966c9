// `vibrogas run`: equilibrate, average, write the observables (see run_command.hpp).
#include "app/run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/make_world.hpp"
#include "app/observable_configs.hpp"
#include "app/output_files.hpp"
#include "app/stop_signal.hpp"
#include "app/version.hpp"
#include "engine/observables/block_average.hpp"
#include "engine/observables/hydro_fit.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/observables/restitution.hpp"
#include "engine/observables/steady_state.hpp"
#include "engine/observables/velocity_pdfs.hpp"
#include "engine/world.hpp"

namespace vg::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

// --- progress ----------------------------------------------------------------------------------
class Progress {
public:
    Progress(std::ostream* out, ProgressMode mode, bool terminal, double interval)
        : out_(out), interval_(interval), t0_(std::chrono::steady_clock::now()), last_(t0_) {
        if (mode == ProgressMode::Auto) mode = terminal ? ProgressMode::Bar : ProgressMode::Lines;
        mode_ = out_ == nullptr ? ProgressMode::None : mode;
    }
    double elapsed() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    }
    // fraction < 0: unknown (equilibration).
    void update(const std::string& phase, double sim_time, std::uint64_t collisions, double fraction, bool force = false) {
        if (mode_ == ProgressMode::None) return;
        const auto now = std::chrono::steady_clock::now();
        const double since = std::chrono::duration<double>(now - last_).count();
        const double every = mode_ == ProgressMode::Bar ? 0.2 : interval_;
        if (!force && since < every) return;
        const double rate = since > 0.0 ? static_cast<double>(collisions - last_collisions_) / since : 0.0;
        last_ = now;
        last_collisions_ = collisions;
        std::ostringstream line;
        line << std::fixed;
        if (mode_ == ProgressMode::Bar && fraction >= 0.0) {
            const int width = 30;
            const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * width));
            line << '[' << std::string(static_cast<std::size_t>(filled), '#')
                 << std::string(static_cast<std::size_t>(width - filled), '.') << "] ";
        }
        line << phase << " t=" << std::setprecision(1) << sim_time << " collisions=" << collisions
             << " rate=" << std::setprecision(0) << rate << "/s";
        if (fraction >= 0.0) {
            line << " " << std::setprecision(0) << 100.0 * fraction << "%";
            const double el = elapsed() - phase_start_;
            if (fraction > 0.0) line << " ETA " << std::setprecision(0) << el * (1.0 - fraction) / fraction << "s";
        }
        if (mode_ == ProgressMode::Bar) {
            *out_ << '\r' << line.str() << "\033[K" << std::flush;
        } else {
            *out_ << "vibrogas: " << line.str() << '\n' << std::flush;
        }
    }
    void begin_phase() { phase_start_ = elapsed(); }
    void finish() {
        if (mode_ == ProgressMode::Bar) *out_ << '\n' << std::flush;
    }

private:
    std::ostream* out_;
    ProgressMode mode_ = ProgressMode::None;
    double interval_;
    std::chrono::steady_clock::time_point t0_, last_;
    std::uint64_t last_collisions_ = 0;
    double phase_start_ = 0.0;
};

// --- derived settings ----------------------------------------------------------------------------

// Mean free time estimate of the start: lambda = 1 / (2 sqrt 2 rho sigma) (paper (C7), d = 2) over
// the speed scale of the driving (v0 of a sawtooth wall, sqrt(T0) of a thermal one, the peak speed
// 2 pi f A of a sinusoidal one).
double mean_free_time(const WorldDef& r) {
    double n = 0.0, sig = 0.0;
    for (const auto& s : r.species) {
        n += static_cast<double>(s.count);
        sig += static_cast<double>(s.count) * s.diameter;
    }
    const double rho = n / (r.lx * r.ly);
    const double lambda = 1.0 / (2.0 * std::numbers::sqrt2 * rho * (sig / n));
    double v = std::sqrt(r.initial.temperature);
    for (const WallDef* w : {&r.bottom, &r.top}) {
        if (w->kind == WallKind::Sawtooth) v = std::max(v, w->velocity);
        if (w->kind == WallKind::Thermal) v = std::max(v, std::sqrt(w->temperature));
        if (w->kind == WallKind::Sinusoidal) v = std::max(v, 2.0 * std::numbers::pi * w->frequency * w->amplitude);
    }
    return lambda / v;
}

// The run-control times a run file leaves at 0: a sample every quarter of a mean free time, windows
// of 50 of them, equilibration capped at 50 windows.
struct RunTimes {
    double tau, sample_interval, window, max_time;
};
RunTimes run_times(const RunFile& run, const WorldDef& resolved) {
    RunTimes t{};
    t.tau = mean_free_time(resolved);
    t.sample_interval = run.average.sample_interval > 0.0 ? run.average.sample_interval : 0.25 * t.tau;
    t.window = run.steady.window_time > 0.0 ? run.steady.window_time : 50.0 * t.tau;
    t.max_time = run.steady.max_time > 0.0 ? run.steady.max_time : 50.0 * t.window;
    return t;
}

// The energy flows between two counter readings: net input from walls and driving, dissipation,
// and the gross exchange that scales their balance (steady_state.hpp).
obs::EnergyWindow energy_flows(double t_end, double mean_energy, const Counters& from, const Counters& to) {
    return {t_end, mean_energy, (to.energy_injected + to.energy_driven) - (from.energy_injected + from.energy_driven),
            to.energy_dissipated - from.energy_dissipated, to.energy_exchanged - from.energy_exchanged};
}

// --- summary helpers -----------------------------------------------------------------------------

struct Flatness {
    double mean = kNaN, max_rel_dev = kNaN;
    int bins = 0;
};

// Max relative deviation of column `c` from its mean over slices with centre in [lo, hi] L.
Flatness flatness(const obs::Profiles& p, const std::string& c, std::pair<double, double> window) {
    Flatness f;
    const auto& v = p.at(c).value;
    std::vector<double> sel;
    for (std::size_t b = 0; b < p.y.size(); ++b) {
        const double u = p.y[b] / p.ly;
        if (u >= window.first && u <= window.second && std::isfinite(v[b])) sel.push_back(v[b]);
    }
    f.bins = static_cast<int>(sel.size());
    if (sel.empty()) return f;
    f.mean = obs::mean_of(sel);
    f.max_rel_dev = 0.0;
    for (double x : sel) f.max_rel_dev = std::max(f.max_rel_dev, std::abs(x - f.mean) / std::abs(f.mean));
    return f;
}

// Max relative deviation of column a from column b over the window.
double max_rel_diff(const obs::Profiles& p, const std::string& a, const std::string& b, std::pair<double, double> window) {
    const auto& va = p.at(a).value;
    const auto& vb = p.at(b).value;
    double m = 0.0;
    bool any = false;
    for (std::size_t k = 0; k < p.y.size(); ++k) {
        const double u = p.y[k] / p.ly;
        const double x = va[k], y = vb[k];
        if (u < window.first || u > window.second || !std::isfinite(x) || !std::isfinite(y) || y == 0.0) continue;
        m = std::max(m, std::abs(x - y) / std::abs(y));
        any = true;
    }
    return any ? m : kNaN;
}

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json scalar_json(const obs::Scalar& s) {
    return {{"value", num(s.value)}, {"error", num(s.error)}};
}

nlohmann::json counters_json(const Counters& c) {
    return {{"events", c.events},
            {"stale_events", c.stale_events},
            {"collisions", c.collisions},
            {"wall_hits", c.wall_hits},
            {"cell_crossings", c.cell_crossings},
            {"kicks", c.kicks},
            {"tc_elastic", c.tc_elastic},
            {"energy_injected", c.energy_injected},
            {"energy_driven", c.energy_driven},
            {"energy_dissipated", c.energy_dissipated},
            {"energy_exchanged", c.energy_exchanged},
            {"wall_impulse_y", {c.wall_impulse_y[0], c.wall_impulse_y[1]}},
            {"virial", c.virial}};
}

}  // namespace

RunFile load_with_flags(const RunOptions& o) {
    // Shortest text that reads back as the same double, kept a TOML float ("1" -> "1.0").
    auto num = [](double v) {
        char buf[32];
        std::string t(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
        if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
        return t;
    };
    LoadOptions lo;
    auto flag = [&](const std::string& name, const std::string& value, std::vector<std::string> sets) {
        lo.flags.push_back({name + " " + value, std::move(sets)});
    };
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
    std::size_t n = 0;
    for (const auto& sp : resolved.species) n += sp.count;
    if (run.average.time == 0.0 && n < 2) {
        throw UsageError(origin("average.collisions") + ": averaging by pair collisions needs at least 2 disks (N = " +
                         std::to_string(n) + " has none); average by time (average.time > 0) instead");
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
        std::ostringstream m;
        m << origin(key) << ": " << value << " is too small for a run reaching t = " << std::setprecision(3) << length
          << " (at most 1e8 steps, and the clock must advance); give at least " << least << ", or 0 for "
          << derived_as << " (" << derived << ")";
        throw UsageError(m.str());
    };
    require_step("average.sample_interval", run.average.sample_interval, 0.25 * tau, "a quarter of the mean free time");
    require_step("steady.window_time", run.steady.window_time, 50.0 * tau, "50 mean free times");
    return run;
}

namespace {

// run.json says "running" from the start; a run that then fails says so there, with the reason,
// instead of looking as if it were still going (it is the only file a failed run writes).
void mark_failed(const std::string& out_dir, const std::string& reason) {
    const std::filesystem::path path = std::filesystem::path(out_dir) / "run.json";
    nlohmann::json manifest;
    try {
        std::ifstream in(path);
        manifest = nlohmann::json::parse(in);
    } catch (const std::exception&) {
        return;  // not written yet (the run failed before starting): nothing to correct
    }
    if (manifest.value("status", "") != "running") return;  // an earlier run's manifest
    manifest["status"] = "failed";
    manifest["complete"] = false;
    manifest["error"] = reason;
    manifest["finished_utc"] = utc_now();
    manifest["note"] = "this run wrote no results: summary.json, profiles.csv and distributions/ in this "
                       "folder, if any, are from an earlier run";
    try {
        write_json(path.string(), manifest);
    } catch (const std::exception&) {
        // The original error is the one to report.
    }
}

RunOutcome run_steps(const RunFile& run, const std::string& out_dir, std::ostream* progress_out,
                     bool progress_is_terminal);

}  // namespace

RunOutcome execute_run(const RunFile& run, const std::string& out_dir, std::ostream* progress_out,
                       bool progress_is_terminal) {
    try {
        return run_steps(run, out_dir, progress_out, progress_is_terminal);
    } catch (const std::exception& e) {
        mark_failed(out_dir, e.what());
        throw;
    }
}

namespace {

RunOutcome run_steps(const RunFile& run, const std::string& out_dir, std::ostream* progress_out,
                     bool progress_is_terminal) {
    namespace fs = std::filesystem;
    const StopSignal signals;
    RunOutcome outcome;
    const std::string started = utc_now();
    Progress progress(progress_out, run.output.progress, progress_is_terminal, run.output.progress_interval);

    World world = make_world(run.world);
    const WorldDef& resolved = world.definition();
    Snapshot snap = world.snapshot();
    const double lx = world.lx(), ly = world.ly();

    const RunTimes times = run_times(run, resolved);
    const double tau = times.tau, dt = times.sample_interval, window = times.window, max_time = times.max_time;

    nlohmann::json manifest;
    manifest["program"] = "vibrogas";
    manifest["version"] = kVersion;
    manifest["git_revision"] = kGitRevision;
    manifest["run_file"] = run.path;
    manifest["parameters"] = to_json(run);
    manifest["seed"] = resolved.seed;
    {
        nlohmann::json sp = nlohmann::json::array();
        for (const auto& s : resolved.species)
            sp.push_back({{"name", s.name}, {"count", s.count}, {"mass", s.mass}, {"diameter", s.diameter},
                          {"inertia_factor", s.inertia_factor}});
        manifest["resolved"] = {{"lx", lx}, {"ly", ly}, {"n", world.size()}, {"species", sp},
                                {"alpha", resolved.alpha}, {"alpha_t", resolved.alpha_t},
                                {"eta0", packing_fraction(resolved)}};
    }
    manifest["derived"] = {{"mean_free_time_estimate", tau}, {"sample_interval", dt}, {"window_time", window},
                           {"max_equilibration_time", max_time}};
    manifest["started_utc"] = started;
    manifest["complete"] = false;
    manifest["status"] = "running";
    write_json((fs::path(out_dir) / "run.json").string(), manifest);

    auto stopped = [&signals] { return signals.requested(); };

    // --- 1. equilibration ----------------------------------------------------------------------
    const obs::ProfileConfig pcfg = profile_config(run, world, snap);
    obs::ProfileAccumulator reference(pcfg);
    obs::SteadyStateDetector detector(run.steady.windows, run.steady.tolerance);
    std::string start_reason = "max_time";
    progress.begin_phase();
    while (!stopped()) {
        const double t0 = world.time();
        const Counters c0 = world.counters();
        reference.start(t0);
        double e_sum = 0.0;
        int e_n = 0;
        const double t_end = t0 + window;
        while (world.time() < t_end && !stopped()) {
            world.advance_to(std::min(world.time() + dt, t_end));
            world.fill_snapshot(snap);
            reference.sample(snap);
            e_sum += world.kinetic_energy();
            ++e_n;
            progress.update("equilibrating", world.time(), world.counters().collisions, -1.0);
        }
        detector.add(energy_flows(world.time(), e_sum / std::max(e_n, 1), c0, world.counters()));
        if (detector.steady() && world.time() >= run.steady.min_time) {
            start_reason = "steady";
            break;
        }
        if (world.time() >= max_time) break;
    }
    const double t_avg0 = world.time();
    const Counters c_avg0 = world.counters();
    {
        nlohmann::json windows = nlohmann::json::array();
        for (const auto& w : detector.history())
            windows.push_back({{"t_end", w.t_end}, {"mean_energy", w.mean_energy}, {"injected", w.injected},
                               {"dissipated", w.dissipated}, {"exchanged", w.exchanged}});
        manifest["steady_state"] = {
            {"criterion", "last `windows` windows each with |E_k - E_{k-1}| <= tol E_{k-1} and "
                          "|injected - dissipated| <= tol max(exchanged, |injected|) (E = time-averaged kinetic "
                          "energy; injected = net energy from walls and driving; exchanged = sum of |energy "
                          "change| over wall hits and kicks)"},
            {"reached", start_reason == "steady"},
            {"averaging_began_at_time", t_avg0},
            {"averaging_began_at_collisions", c_avg0.collisions},
            {"reason", stopped() ? "interrupted" : start_reason},
            {"windows", windows}};
    }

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
        if (c_avg0.collisions > 0) per_collision = std::max(per_collision, t_avg0 / static_cast<double>(c_avg0.collisions));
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
        world.advance_to(t_next);
        if (!by_time) {
            if (world.counters().collisions != last_collisions) {
                last_collisions = world.counters().collisions;
                last_collision_time = world.time();
            } else if (world.time() - last_collision_time > collision_gap_cap) {
                std::ostringstream m;
                m << "averaging by collisions stopped at t = " << world.time() << ": no pair collision in the last "
                  << world.time() - last_collision_time << " time units (1000 mean times between collisions), "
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
    outcome.complete = !signals.requested();
    const double t_end = world.time();

    // --- 3. results --------------------------------------------------------------------------------
    const obs::Profiles prof = profiles.profiles(t_end);
    // The velocity moments are rescaled by the field in effect when the tables are made: the final
    // profile of the whole averaging window (the histograms keep the running field they were binned with).
    velocities.set_field(obs::temperature_field(prof));
    const auto regions = profiles.regions(t_end);
    const std::size_t ns = pcfg.species.size();

    std::vector<std::string> notes = {
        std::string("vibrogas ") + kVersion + " (" + kGitRevision + ") profiles, run file " + run.path,
        "time averages over " + std::to_string(prof.samples) + " samples (every " + std::to_string(dt) +
            " time units) and " + std::to_string(prof.duration) + " time units, in " +
            std::to_string(prof.y.size()) + " slices of height dy = " + std::to_string(prof.dy) + " (L = " +
            std::to_string(ly) + ")",
        "y: slice centre; rho: number density; eta: packing fraction (pi/4 sum rho_s sigma_s^2); T = (Tx + Ty)/2 "
        "with Ti = <m v_i^2>; Tr = <I w^2>; A = (Ty - Tx)/(2T); u_y: mean vertical velocity (0 in a steady state)",
        "P_ideal = sum rho_s T_s; P_eos: eq. (4) with chi_ij of Jenkins-Mancini (= eq. (7) with Henderson chi for one "
        "species); P_virial2: eq. (4) with chi = 1; P_eq11: eq. (11) as printed (two species); P_yy_*: the same with "
        "Ty_s in place of T_s (yy component)",
        "P_yy_measured = P_yy_kinetic (sum m v_y^2 / slice area) + P_yy_collisional (Irving-Kirkwood momentum flux of "
        "pair collisions and wall contacts, averaged over the slice); P_xx_measured, P_xy_measured likewise",
        "per species columns end in _<name>; gamma = T_2/T_1, gamma_x, gamma_y, gamma_r = Tr_2/Tr_1 (two species)",
        "<col>_err: standard error of the mean from " + std::to_string(prof.blocks) +
            " block averages (nan with fewer than two blocks)",
        "mid-cell values (summary.json) pool the particles of " + std::to_string(run.observables.mid_cell.first) +
            " L to " + std::to_string(run.observables.mid_cell.second) + " L",
    };
    if (!outcome.complete) notes.push_back("INCOMPLETE: the run was interrupted; averages so far");
    write_file_atomic((fs::path(out_dir) / "profiles.csv").string(), profiles_csv(prof, notes));

    const fs::path dist = fs::path(out_dir) / "distributions";
    fs::create_directories(dist);
    const obs::PdfTable cx = velocities.cx();
    for (const obs::PdfTable& t :
         {cx, velocities.cx_slices(), velocities.cy_slices(), velocities.omega(), restitution.alpha1d(),
          restitution.alpha1d_tail(), restitution.alpha1d_given_gx(), restitution.beta()}) {
        write_file_atomic((dist / (t.name + ".csv")).string(), pdf_csv(t));
    }

    // Summary scalars.
    nlohmann::json summary;
    summary["complete"] = outcome.complete;
    for (const auto& r : regions) {
        nlohmann::json j;
        j["range"] = {r.lo, r.hi};
        for (const auto& v : r.values) j[v.name] = scalar_json(v);
        summary[r.name] = j;
    }
    const auto& mid = regions.front();
    summary["anisotropy_plateau"] = scalar_json(mid.at("A"));
    if (ns == 2) {
        for (const char* k : {"gamma", "gamma_x", "gamma_y", "gamma_r"}) summary[k] = scalar_json(mid.at(k));
    }
    {
        std::vector<double> u;
        for (double y : prof.y) u.push_back(y / ly);
        const auto fit = obs::fit_eq8(u, prof.at("T").value, prof.at("T").error, run.observables.fit_window.first,
                                      run.observables.fit_window.second);
        summary["eq8_fit"] = {{"window", {run.observables.fit_window.first, run.observables.fit_window.second}},
                              {"xi_m", num(fit.xi_m)},
                              {"xi_m_error", num(fit.xi_m_error)},
                              {"T0", num(fit.t0)},
                              {"T0_error", num(fit.t0_error)},
                              {"rms_residual", num(fit.rms_residual)},
                              {"max_abs_residual", num(fit.max_abs_residual)},
                              {"points", fit.points},
                              {"residuals", fit.residual}};
        summary["xi_m"] = num(fit.xi_m);
        if (ns == 2) {
            for (const auto& name : prof.species_names) {
                const auto f = obs::fit_eq8(u, prof.at("T_" + name).value, prof.at("T_" + name).error,
                                            run.observables.fit_window.first, run.observables.fit_window.second);
                summary["eq8_fit"]["species_" + name] = {{"xi_m", num(f.xi_m)}, {"T0", num(f.t0)},
                                                         {"rms_residual", num(f.rms_residual)}};
            }
        }
    }
    {
        const auto tail = restitution.tail_fit();
        summary["alpha1d"] = {{"tail_exponent", num(tail.exponent)},
                              {"tail_exponent_error", num(tail.exponent_error)},
                              {"tail_range", {run.observables.tail_range.first, run.observables.tail_range.second}},
                              {"fraction_above_1", num(restitution.fraction_above_one())},
                              {"collisions", restitution.collisions()}};
        summary["alpha1d_tail_exponent"] = num(tail.exponent);
    }
    {
        const auto fl = flatness(prof, "P_yy_measured", run.observables.flatness);
        const auto pb = profiles.wall_pressure(0, t_end), pt = profiles.wall_pressure(1, t_end);
        const bool walls = !is_periodic_y(resolved);  // a periodic box has no wall force to report
        summary["P_yy"] = {
            {"window", {run.observables.flatness.first, run.observables.flatness.second}},
            {"measured_mean", num(fl.mean)},
            {"flatness", num(fl.max_rel_dev)},
            {"wall_bottom", walls ? scalar_json(pb) : nlohmann::json(nullptr)},
            {"wall_top", walls ? scalar_json(pt) : nlohmann::json(nullptr)},
            {"measured_vs_wall_bottom", walls ? num(fl.mean / pb.value - 1.0) : nlohmann::json(nullptr)},
            {"measured_vs_wall_top", walls ? num(fl.mean / pt.value - 1.0) : nlohmann::json(nullptr)},
            {"eos_yy_max_rel_dev", num(max_rel_diff(prof, "P_yy_eos", "P_yy_measured", run.observables.flatness))},
            {"virial2_yy_max_rel_dev",
             num(max_rel_diff(prof, "P_yy_virial2", "P_yy_measured", run.observables.flatness))},
            {"ideal_yy_max_rel_dev", num(max_rel_diff(prof, "P_yy_ideal", "P_yy_measured", run.observables.flatness))},
            {"eos_T_max_rel_dev", num(max_rel_diff(prof, "P_eos", "P_yy_measured", run.observables.flatness))}};
        summary["P_yy_flatness"] = num(fl.max_rel_dev);
    }
    {
        // Walls and driving over the averaging window, from the engine's counters.
        const obs::EnergyWindow w = energy_flows(t_end, kNaN, c_avg0, world.counters());
        summary["energy_balance_residual"] = num(obs::energy_balance(w.injected, w.dissipated, w.exchanged));
    }
    summary["cx_bulk"] = {{"a2", num(cx.stat("P_all.a2").value)},
                          {"kurtosis", num(cx.stat("P_all.kurtosis").value)},
                          {"c2", num(cx.stat("P_all.c2").value)}};
    write_json((fs::path(out_dir) / "summary.json").string(), summary);

    const Counters& c = world.counters();
    const double wall_s = progress.elapsed();
    manifest["counters"] = counters_json(c);
    manifest["averaging"] = {{"began_at_time", t_avg0},
                             {"ended_at_time", t_end},
                             {"time", t_end - t_avg0},
                             {"collisions", c.collisions - c_avg0.collisions},
                             {"samples", prof.samples},
                             {"blocks", prof.blocks}};
    manifest["wall_seconds"] = wall_s;
    manifest["collisions_per_second"] = wall_s > 0.0 ? static_cast<double>(c.collisions) / wall_s : 0.0;
    manifest["events_per_collision"] =
        c.collisions > 0 ? static_cast<double>(c.events) / static_cast<double>(c.collisions) : 0.0;
    manifest["finished_utc"] = utc_now();
    manifest["complete"] = outcome.complete;
    manifest["status"] = outcome.complete ? "complete" : "interrupted";
    if (!outcome.complete) manifest["signal"] = outcome.signal;
    write_json((fs::path(out_dir) / "run.json").string(), manifest);
    outcome.manifest = manifest;
    outcome.summary = summary;
    return outcome;
}

}  // namespace

namespace {

int run_main(const RunOptions& o) {
    const RunFile run = load_with_flags(o);
    prepare_output_dir(run.output.dir);
    const RunOutcome r = execute_run(run, run.output.dir, &std::cerr, ::isatty(STDERR_FILENO) != 0);
    const auto& s = r.summary;
    auto show = [](const nlohmann::json& j) {
        std::ostringstream o2;
        if (j.is_number()) o2 << std::setprecision(4) << j.get<double>();
        else o2 << j.dump();
        return o2.str();
    };
    std::cout << "vibrogas run: " << (r.complete ? "complete" : "INTERRUPTED") << ", files in " << run.output.dir << '\n'
              << "  averaging from t = " << show(r.manifest["averaging"]["began_at_time"]) << " for "
              << show(r.manifest["averaging"]["time"]) << " (" << r.manifest["averaging"]["collisions"]
              << " collisions, " << show(r.manifest["collisions_per_second"]) << " collisions/s)\n"
              << "  mid-cell T = " << show(s["mid_cell"]["T"]["value"]) << ", A = " << show(s["anisotropy_plateau"]["value"])
              << ", xi_m = " << show(s["xi_m"]) << '\n'
              << "  P_yy measured = " << show(s["P_yy"]["measured_mean"]) << " (flatness " << show(s["P_yy_flatness"])
              << "), walls " << (s["P_yy"]["wall_bottom"].is_null() ? std::string("none (periodic)")
                                                                     : show(s["P_yy"]["wall_bottom"]["value"]) + " / " +
                                                                           show(s["P_yy"]["wall_top"]["value"]))
              << ", eq. (4)/(7) with Ty max deviation " << show(s["P_yy"]["eos_yy_max_rel_dev"]) << '\n'
              << "  alpha_1d tail exponent = " << show(s["alpha1d_tail_exponent"]) << ", energy balance residual "
              << show(s["energy_balance_residual"]) << '\n';
    if (s.contains("gamma")) {
        std::cout << "  gamma = " << show(s["gamma"]["value"]) << ", gamma_x = " << show(s["gamma_x"]["value"])
                  << ", gamma_y = " << show(s["gamma_y"]["value"]) << ", gamma_r = " << show(s["gamma_r"]["value"]) << '\n';
    }
    // The manifest records it, but a summary that looks like every other one hid it.
    if (r.manifest["steady_state"].value("reason", "") == "max_time") {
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
    CLI::App* sub = cli.add_subcommand("run", "Run to a steady state, average, write profiles and distributions");
    sub->add_option("runfile", opts->run_file, "run file (TOML), e.g. assets/presets/default.toml")->required();
    sub->add_option("--out", opts->out, "output folder (default: [output] dir of the run file)");
    sub->add_option("--set", opts->sets, "override a run-file key, e.g. --set walls.kind=thermal (repeatable)");
    // --n and --seed are checked on the text (CLI11's own range message prints 300 digits, and a
    // seed above 2^63 - 1 cannot be written in a run file, whose integers are TOML's int64).
    auto whole = [](std::uint64_t lo, std::uint64_t hi, std::string what) {
        return CLI::Validator(
            [lo, hi, what](std::string& text) -> std::string {
                std::uint64_t v = 0;
                const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
                if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi) {
                    return "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + " (" +
                           what + "), got " + text;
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
