#include "app/explore/explore_bench.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <ostream>
#include <vector>

#include "app/explore/explorer.hpp"
#include "app/explore/ui_panel.hpp"

namespace vg::app::explore {
namespace {

using clock = std::chrono::steady_clock;

double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double ms_since(clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(clock::now() - t0).count();
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

std::unique_ptr<Explorer> open(const ExploreBenchOptions& o, std::size_t n) {
    ExplorerOptions eo;
    eo.run_path = o.run_path;
    eo.set = {"particles.n=" + std::to_string(n)};
    eo.mode = EngineMode::Threaded;
    eo.backend = o.backend;
    auto e = std::make_unique<Explorer>(eo);
    e->apply(act::Speed{0.0});  // as fast as it goes
    e->apply(act::Play{});
    return e;
}

// UI frames for `seconds` while the engine runs: frame times, and how many frames showed a newer
// engine state than the one before (frames of motion).
nlohmann::json frames(Explorer& e, double seconds) {
    std::vector<double> ms;
    int motion = 0;
    double last = e.state().frame.live.snapshot.time;
    const double t0 = last, cpu0 = thread_cpu_ms();
    const auto start = clock::now();
    while (ms_since(start) < 1e3 * seconds) {
        const auto f0 = clock::now();
        e.draw_frame();
        ms.push_back(ms_since(f0));
        const double t = e.state().frame.live.snapshot.time;
        motion += t != last ? 1 : 0;
        last = t;
    }
    const double wall = ms_since(start) / 1e3;
    double sum = 0;
    for (double m : ms) sum += m;
    nlohmann::json j;
    j["n"] = e.state().frame.live.snapshot.size();
    j["ui_frames"] = ms.size();
    j["frame_ms_mean"] = sum / static_cast<double>(ms.size());
    j["frame_ms_p95"] = quantile(ms, 0.95);
    j["frame_ms_worst"] = quantile(ms, 1.0);
    j["ui_thread_cpu_ms_per_frame"] = (thread_cpu_ms() - cpu0) / static_cast<double>(ms.size());
    j["motion_frames_per_s"] = motion / wall;
    j["simulated_time"] = last - t0;
    j["wall_s"] = wall;
    return j;
}

// From a key press to the frame that shows its effect (space toggles play/pause), several times.
nlohmann::json answers(Explorer& e, int presses) {
    std::vector<double> ms;
    const int space = key_index("space");
    for (int k = 0; k < presses; ++k) {
        const bool was = e.state().playing;
        const auto t0 = clock::now();
        e.queue_input({-1, -1, false, space, 0});
        e.queue_input({-1, -1, false, -1, 0});
        while (e.state().playing == was && ms_since(t0) < 5000) e.draw_frame();
        ms.push_back(ms_since(t0));
        e.settle();
        if (!e.state().playing) e.apply(act::Play{});
    }
    nlohmann::json j;
    j["presses"] = presses;
    j["answer_ms_mean"] = [&] {
        double s = 0;
        for (double m : ms) s += m;
        return s / static_cast<double>(ms.size());
    }();
    j["answer_ms_worst"] = quantile(ms, 1.0);
    return j;
}

}  // namespace

nlohmann::json bench_explore(const ExploreBenchOptions& o, std::ostream& progress) {
    nlohmann::json j;
    j["case"] = "explore";
    j["size"] = "1280x720";
    {
        progress << "explore bench: N = 500, UI frame time with the engine flat out..." << std::endl;
        auto e = open(o, 500);
        j["ui_frame"] = frames(*e, o.seconds);
        j["ui_frame"]["target"] = "frame_ms_p95 < 50";
        j["ui_frame"]["met"] = j["ui_frame"]["frame_ms_p95"].get<double>() < 50.0;
    }
    {
        progress << "explore bench: N = 2000, frames of motion per second..." << std::endl;
        auto e = open(o, 2000);
        j["motion"] = frames(*e, o.seconds);
        j["motion"]["target"] = "motion_frames_per_s >= 20";
        j["motion"]["met"] = j["motion"]["motion_frames_per_s"].get<double>() >= 20.0;
    }
    if (o.large) {
        progress << "explore bench: N = 100000, the UI's answer to a key..." << std::endl;
        auto e = open(o, 100000);
        nlohmann::json large = frames(*e, o.seconds);
        large.update(answers(*e, 5));
        large["target"] = "answer_ms_worst <= 100";
        large["met"] = large["answer_ms_worst"].get<double>() <= 100.0;
        j["large"] = large;
    }
    return j;
}

}  // namespace vg::app::explore
