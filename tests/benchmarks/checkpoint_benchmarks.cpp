// Checkpoint cost (README, Checkpoints): the whole path of a checkpoint of N disks, World::save_state
// into bytes, the envelope with its CRC-32 checksums and the atomic write of DIR/checkpoint.vgck;
// and reading one back (read, checks, World::restore with its full validation). Target: N = 10^6
// written in under 2 s.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>

#include "app/checkpoint/checkpoint_file.hpp"
#include "engine/world.hpp"

namespace {

namespace fs = std::filesystem;

vg::WorldDef gas(std::size_t n) {
    vg::WorldDef d;
    d.species[0].count = n;
    d.eta0 = 0.3;
    d.alpha_all = 0.95;
    d.seed = 1;
    d.bottom.kind = d.top.kind = vg::WallKind::Periodic;
    return d;
}

fs::path scratch(const char* name) {
    const fs::path dir = fs::temp_directory_path() / ("vibrogas_bench_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

vg::app::CheckpointMeta meta() {
    vg::app::CheckpointMeta m;
    m.version = "bench";
    m.revision = "bench";
    m.phase = "averaging";
    return m;
}

void BM_CheckpointWrite(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    vg::World world(gas(n));
    world.advance_events(n);  // a state in motion: events pending, slots sorted
    const fs::path file = scratch("write.vgck");
    std::size_t bytes = 0;
    for (auto _ : state) {
        vg::ByteWriter out;
        world.save_state(out);
        vg::app::write_checkpoint(file, meta(), out.bytes());
        bytes = fs::file_size(file);
    }
    state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
    fs::remove_all(file.parent_path());
}
BENCHMARK(BM_CheckpointWrite)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CheckpointRead(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const vg::WorldDef def = gas(n);
    vg::World world(def);
    world.advance_events(n);
    const fs::path file = scratch("read.vgck");
    vg::ByteWriter out;
    world.save_state(out);
    vg::app::write_checkpoint(file, meta(), out.bytes());
    for (auto _ : state) {
        const vg::app::Checkpoint c = vg::app::read_checkpoint(file);
        vg::ByteReader in = c.state();
        benchmark::DoNotOptimize(vg::World::restore(def, in).time());
    }
    fs::remove_all(file.parent_path());
}
BENCHMARK(BM_CheckpointRead)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
BENCHMARK_MAIN();
