// Renderer benchmark: drawing plus readback at 1280x720 for 10^4 and 10^5 disks, PNG encoding, and
// H.264 encoding of 720p frames. Run: build-*/tests/render/render_benchmark
// (numbers recorded in render/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include "render/draw/renderer.hpp"
#include "render/output/movie_sink.hpp"
#include "render/output/png_io.hpp"
#include "tests/support/render_fixture.hpp"

namespace {

using namespace vg::render;

// An activated GL context, or nullptr after marking the benchmark skipped with the reason.
std::unique_ptr<GlContext> context_or_skip(benchmark::State& state) {
    std::string why;
    auto context = vg::testing::try_context(why);
    if (!context) state.SkipWithError(why.c_str());
    return context;
}

void BM_DrawAndReadback(benchmark::State& state) {
    const auto context = context_or_skip(state);
    if (!context) return;
    const vg::Snapshot s = vg::testing::dense_state(static_cast<std::size_t>(state.range(0)), 0.3);
    RendererOptions o;
    o.width = 1280;
    o.height = 720;
    o.colour = state.range(1) == 0 ? ColourMode::Species : ColourMode::Temperature;
    Renderer renderer(o);
    Image image;
    for (auto _ : state) {
        renderer.render(s, {}, {}, image);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    state.counters["frames/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DrawAndReadback)
    ->Args({10000, 0})
    ->Args({100000, 0})
    ->Args({10000, 1})
    ->Args({100000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PlotsPanel(benchmark::State& state) {
    const auto context = context_or_skip(state);
    if (!context) return;
    const vg::Snapshot s = vg::testing::fixed_state();
    const PlotPanels panels = vg::testing::fixed_panels(s.ly);
    RendererOptions o;
    Renderer renderer(o);
    Image image;
    for (auto _ : state) renderer.render(s, {}, panels, image);
    state.counters["frames/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlotsPanel)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PngFast(benchmark::State& state) {
    const auto context = context_or_skip(state);
    if (!context) return;
    RendererOptions o;
    Renderer renderer(o);
    Image image;
    renderer.render(vg::testing::dense_state(500, 0.04), {}, {}, image);
    const std::string path = std::string(VIBROGAS_TEST_OUTPUT_DIR) + "/bench.png";
    for (auto _ : state) write_png(path, image, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_PngFast)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Mp4_720p_100Frames(benchmark::State& state) {
    const auto context = context_or_skip(state);
    if (!context) return;
    RendererOptions o;
    Renderer renderer(o);
    vg::Snapshot s = vg::testing::dense_state(500, 0.04);
    std::vector<Image> frames(100);
    for (std::size_t k = 0; k < frames.size(); ++k) {
        for (auto& p : s.position) p.x = std::fmod(p.x + 0.05, s.lx);
        renderer.render(s, {}, {}, frames[k]);
    }
    const std::string path = std::string(VIBROGAS_TEST_OUTPUT_DIR) + "/bench.mp4";
    for (auto _ : state) {
        MovieSink sink(path, MovieOptions{});
        for (const Image& f : frames) sink.push(f);
        sink.finish();
    }
}
BENCHMARK(BM_Mp4_720p_100Frames)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
