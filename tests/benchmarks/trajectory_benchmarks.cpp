// The cost of `--trajectory-every` (issue 17: "writing a trajectory every 1.0 time units at N = 500
// costs under 5% of the run's time"), README "Trajectories". Benchmarks, not tests: nothing here
// asserts a time. Run: build/tests/benchmarks/vibrogas_trajectory_benchmarks
//
// BM_TrajectoryWriter: one frame of N disks appended (gathered, checksummed, written by the batch):
// wall time per frame, and the CPU time per frame of the calling (simulation) thread and of the
// whole process (the writer's thread included); in single precision without spins (the default
// preset's file: smooth disks) or in double precision with spins (what format 1 always wrote).
// BM_DefaultRunTrajectoryCost: the default preset (N = 500) with its averaging cut to
// --average-time, run without and then with --trajectory-every 1 in each iteration (pairs, so a
// change in the machine's load hits both), reporting each one's CPU and wall seconds and the
// overheads in percent: of the process's CPU time (every thread) and of the run thread's alone
// (what the run waits for when the writer thread has a core of its own).
#include <benchmark/benchmark.h>
#include <sys/resource.h>  // RUSAGE_THREAD (glibc, _GNU_SOURCE: g++ defines it)

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>

#include "app/make_world.hpp"
#include "app/run/command.hpp"
#include "app/run_file/run_file.hpp"
#include "app/trajectory/trajectory_writer.hpp"
#include "engine/world.hpp"

namespace {

namespace fs = std::filesystem;

double cpu_seconds(int who) {
    rusage u{};
    getrusage(who, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("vibrogas_bench_" + std::to_string(::getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

vg::app::RunFile default_run(double average_time) {
    vg::app::RunFile run = vg::app::load_run_file(VIBROGAS_DEFAULT_PRESET, {});
    run.average.time = average_time;
    run.output.progress = vg::app::ProgressMode::None;
    return run;
}

// Arguments: N; 0 = batches written by the writer's thread while the next gathers (the default),
// 1 = the caller waits for each batch's write (the wall time of writing on the simulation thread,
// as before the writer thread; the CPU time is then the writer thread's); 0 = single precision
// without spins, 1 = double precision with spins.
void BM_TrajectoryWriter(benchmark::State& state) {
    vg::WorldDef def = default_run(1.0).world;
    def.species[0].count = 0;
    def.n_total = static_cast<std::size_t>(state.range(0));
    const bool wait_for_writes = state.range(1) == 1;
    vg::World world = vg::app::make_world(def);
    vg::Snapshot s;
    world.fill_snapshot(s);
    const fs::path dir = scratch("writer");
    vg::app::TrajectoryMetadata meta;
    meta.every = 1.0;
    const bool full = state.range(2) == 1;
    meta.precision = full ? vg::app::TrajectoryPrecision::Double : vg::app::TrajectoryPrecision::Single;
    meta.spin = full;
    const std::size_t batch = std::clamp<std::size_t>((std::size_t{1} << 20) / (40 * s.size()), 1, 256);
    std::size_t frames = 0;
    double caller = 0.0, process = 0.0;
    {
        vg::app::TrajectoryWriter writer(dir / "trajectory.h5", s, meta, wait_for_writes ? batch : 0);
        const double c0 = cpu_seconds(RUSAGE_THREAD), p0 = cpu_seconds(RUSAGE_SELF);
        for (auto _ : state) {
            s.time += 1.0;  // the data of every frame differs a little, as in a run
            s.position[frames % s.size()].x += 1e-9;
            writer.append(s);
            ++frames;
        }
        writer.finish();
        caller = cpu_seconds(RUSAGE_THREAD) - c0;
        process = cpu_seconds(RUSAGE_SELF) - p0;
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(frames));
    state.counters["caller_cpu_us_per_frame"] = 1e6 * caller / static_cast<double>(frames);
    state.counters["process_cpu_us_per_frame"] = 1e6 * process / static_cast<double>(frames);
    fs::remove_all(dir);
}
BENCHMARK(BM_TrajectoryWriter)->ArgsProduct({{500, 10000}, {0, 1}, {0, 1}})->UseRealTime();

void BM_DefaultRunTrajectoryCost(benchmark::State& state) {
    const double average_time = static_cast<double>(state.range(0));
    double cpu[2] = {0, 0}, main[2] = {0, 0}, wall[2] = {0, 0};
    for (auto _ : state) {
        for (int with = 0; with < 2; ++with) {
            vg::app::RunFile run = default_run(average_time);
            run.output.trajectory_every = with ? 1.0 : 0.0;
            const fs::path out = scratch(with ? "with" : "without");
            const double c0 = cpu_seconds(RUSAGE_SELF), m0 = cpu_seconds(RUSAGE_THREAD);
            const auto t0 = std::chrono::steady_clock::now();
            vg::app::execute_run(run, out.string(), nullptr, false);
            wall[with] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            cpu[with] += cpu_seconds(RUSAGE_SELF) - c0;
            main[with] += cpu_seconds(RUSAGE_THREAD) - m0;
            fs::remove_all(out);
        }
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["cpu_without_s"] = cpu[0] / n;
    state.counters["cpu_with_s"] = cpu[1] / n;
    state.counters["wall_without_s"] = wall[0] / n;
    state.counters["wall_with_s"] = wall[1] / n;
    state.counters["cpu_overhead_pct"] = 100.0 * (cpu[1] / cpu[0] - 1.0);
    state.counters["run_thread_cpu_with_s"] = main[1] / n;
    state.counters["run_thread_overhead_pct"] = 100.0 * (main[1] / main[0] - 1.0);
    state.counters["wall_overhead_pct"] = 100.0 * (wall[1] / wall[0] - 1.0);
}
BENCHMARK(BM_DefaultRunTrajectoryCost)->Arg(10000)->Iterations(3)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
