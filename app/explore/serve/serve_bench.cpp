#include "app/explore/serve/serve_bench.hpp"

#include <pthread.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <thread>

#include "app/explore/explorer.hpp"
#include "app/explore/serve/access_token.hpp"
#include "app/explore/serve/bench_client.hpp"
#include "app/explore/serve/explore_page.hpp"
#include "app/explore/serve/serve_loop.hpp"

namespace vg::app::explore {
namespace {

using clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// CPU time (ms) of this process's threads, by group: "ui" (the main thread), "llvmpipe" (Mesa's
// rasteriser threads), and the threads vibrogas names (vg-engine, vg-encode, vg-web, vg-client).
// From /proc/self/task/*/schedstat (nanoseconds on the CPU).
std::map<std::string, double> cpu_by_thread() {
    std::map<std::string, double> out;
    const std::string self = std::to_string(getpid());
    std::error_code ec;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
        std::ifstream comm_file(task.path() / "comm"), sched(task.path() / "schedstat");
        std::string comm;
        double ns = 0;
        if (!std::getline(comm_file, comm) || !(sched >> ns)) continue;
        std::string group = comm.rfind("llvmpipe", 0) == 0 ? "llvmpipe"
                            : comm.rfind("vg-", 0) == 0    ? comm
                                                           : "other";
        if (task.path().filename() == self) group = "ui";
        out[group] += ns * 1e-6;
    }
    return out;
}

// How many of this process's threads are Mesa's llvmpipe rasterisers (LP_NUM_THREADS, default one
// a CPU).
int llvmpipe_threads() {
    int n = 0;
    std::error_code ec;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
        std::ifstream comm_file(task.path() / "comm");
        std::string comm;
        if (std::getline(comm_file, comm) && comm.rfind("llvmpipe", 0) == 0) ++n;
    }
    return n;
}

double seconds_since(clock::time_point t) {
    return std::chrono::duration<double>(clock::now() - t).count();
}

double ms_between(clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

std::string pointer(float x, float y, int buttons, std::uint32_t seq) {
    return nlohmann::json{{"type", "pointer"}, {"x", x}, {"y", y}, {"buttons", buttons}, {"seq", seq}}.dump();
}

struct Measured {
    nlohmann::json frames, clicks;
    std::string error;
};

// The client's side: frames per second, then clicks; runs beside the UI loop, stops it at the end.
void drive(const ServeBenchOptions& o, unsigned short port, const std::string& token, ServeLoop& loop,
           std::atomic<bool>& stop, Measured& out, std::ostream& progress) {
    pthread_setname_np(pthread_self(), "vg-bench");
    try {
        BenchClient client(port, token);
        if (!client.wait_for_size(o.width, o.height, std::chrono::seconds(60)))
            throw std::runtime_error("no frame of the asked size within 60 s");
        std::this_thread::sleep_for(milliseconds(1000));  // warm-up

        progress << "serve bench: frames reaching the client for " << o.seconds << " s..." << std::endl;
        const BenchClient::Counters c0 = client.counters();
        const ServeLoopStats s0 = loop.stats();
        const auto cpu0 = cpu_by_thread();
        loop.reset_worst();
        const auto t0 = clock::now();
        std::this_thread::sleep_for(std::chrono::duration<double>(o.seconds));
        const BenchClient::Counters c1 = client.counters();
        const ServeLoopStats s1 = loop.stats();
        const auto cpu1 = cpu_by_thread();
        const double wall = seconds_since(t0);

        const auto pictures = static_cast<double>(c1.pictures - c0.pictures);
        const auto drawn = static_cast<double>(s1.draw.count - s0.draw.count);
        const auto encodes = static_cast<double>(s1.publish.encode.count - s0.publish.encode.count);
        const auto compares = static_cast<double>(s1.publish.compare.count - s0.publish.compare.count);
        auto per = [](double total, double count) { return count > 0 ? total / count : 0.0; };
        auto cpu = [&](const std::string& g) {
            const auto a = cpu0.find(g), b = cpu1.find(g);
            return (b == cpu1.end() ? 0.0 : b->second) - (a == cpu0.end() ? 0.0 : a->second);
        };
        nlohmann::json f;
        f["pictures_per_s"] = pictures / wall;
        f["same_picture_messages_per_s"] = static_cast<double>(c1.seq_only - c0.seq_only) / wall;
        f["ui_frames_drawn_per_s"] = drawn / wall;
        f["jpeg_kB_mean"] = per(static_cast<double>(c1.bytes - c0.bytes) / 1e3, pictures);
        f["wall_s"] = wall;
        f["target"] = "pictures_per_s >= 20";
        f["met"] = pictures / wall >= 20.0;
        // Per stage: wall and CPU time per call (ms).
        nlohmann::json st;
        st["draw"] = {{"per_frame_drawn_wall_ms", per(s1.draw.wall_ms - s0.draw.wall_ms, drawn)},
                      {"per_frame_drawn_ui_cpu_ms", per(s1.draw.cpu_ms - s0.draw.cpu_ms, drawn)},
                      {"per_frame_drawn_llvmpipe_cpu_ms", per(cpu("llvmpipe"), drawn)},
                      {"worst_wall_ms", s1.draw.worst_wall_ms},
                      {"worst_ui_cpu_ms", s1.draw.worst_cpu_ms}};
        st["compare"] = {
            {"per_frame_wall_ms", per(s1.publish.compare.wall_ms - s0.publish.compare.wall_ms, compares)},
            {"per_frame_cpu_ms", per(s1.publish.compare.cpu_ms - s0.publish.compare.cpu_ms, compares)}};
        st["encode_jpeg"] = {
            {"per_frame_wall_ms", per(s1.publish.encode.wall_ms - s0.publish.encode.wall_ms, encodes)},
            {"per_frame_cpu_ms", per(s1.publish.encode.cpu_ms - s0.publish.encode.cpu_ms, encodes)},
            {"encoded_per_s", encodes / wall}};
        st["server_thread"] = {{"per_picture_cpu_ms", per(cpu("vg-web"), pictures)}};
        st["client_decode"] = {{"per_picture_cpu_ms", per(c1.decode_cpu_ms - c0.decode_cpu_ms, pictures)},
                               {"client_thread_per_picture_cpu_ms", per(cpu("vg-client"), pictures)}};
        st["ui_thread_total_cpu_ms_per_frame_drawn"] = per(cpu("ui"), drawn);
        st["engine_thread_cpu_share"] = cpu("vg-engine") / (1e3 * wall);
        f["stages"] = st;
        // What one frame costs from drawing to the client's decoded picture, with every drawn frame
        // sent; on one free core (the engine's thread runs flat out on the other) this is the rate.
        const double per_frame = per(cpu("ui") + cpu("llvmpipe"), drawn) +
                                 per(s1.publish.encode.cpu_ms - s0.publish.encode.cpu_ms, encodes) +
                                 per(cpu("vg-web") + cpu("vg-client"), pictures);
        f["cpu_ms_per_frame_end_to_end"] = per_frame;
        f["idle_estimate_frames_per_s_one_core"] = per_frame > 0 ? 1e3 / per_frame : 0.0;
        out.frames = f;

        progress << "serve bench: " << o.clicks << " clicks on the play/pause button..." << std::endl;
        // The panel's play/pause button at 1280x720 (the browser test clicks it too).
        const float bx = 985.0f * static_cast<float>(o.width) / 1280.0f, by = 53.0f;
        std::uint32_t seq = 0;
        std::vector<double> from_release, from_press;
        int answered = 0;
        for (int k = 0; k < o.clicks; ++k) {
            client.send_text(pointer(bx, by, 0, ++seq));
            std::this_thread::sleep_for(milliseconds(200));
            const auto pressed = clock::now();
            client.send_text(pointer(bx, by, 1, ++seq));
            std::this_thread::sleep_for(milliseconds(60));
            const auto released = clock::now();
            client.send_text(pointer(bx, by, 0, ++seq));
            const auto shown = client.wait_for_seq(seq, milliseconds(10000));
            if (shown) {
                ++answered;
                from_release.push_back(ms_between(released, *shown));
                from_press.push_back(ms_between(pressed, *shown));
            }
            std::this_thread::sleep_for(milliseconds(300));
        }
        nlohmann::json c;
        c["clicks"] = o.clicks;
        c["answered"] = answered;
        c["release_to_frame_ms"] = from_release;
        c["press_to_frame_ms"] = from_press;
        const double worst =
            from_release.empty() ? 1e9 : *std::max_element(from_release.begin(), from_release.end());
        c["release_to_frame_ms_worst"] = worst;
        c["target"] = "release_to_frame_ms_worst <= 150";
        c["met"] = answered == o.clicks && worst <= 150.0;
        out.clicks = c;
    } catch (const std::exception& e) {
        out.error = e.what();
    }
    stop = true;
}

}  // namespace

nlohmann::json bench_serve(const ServeBenchOptions& o, std::ostream& progress) {
    ExplorerOptions eo;
    eo.run_path = o.run_path;
    eo.set = {"particles.n=" + std::to_string(o.n)};
    eo.mode = EngineMode::Threaded;
    eo.backend = o.backend;
    eo.width = o.width;
    eo.height = o.height;
    eo.out_dir = std::filesystem::temp_directory_path().string();
    Explorer explorer(eo);
    explorer.apply(act::Speed{0.0});  // as fast as it goes
    explorer.apply(act::Play{});

    ServeOptions so;
    so.token = new_token();
    so.fps = o.fps;
    so.jpeg_quality = o.jpeg_quality;
    WebServer server("127.0.0.1", 0, so.token, std::string(explore_page()));
    Measured m;
    {
        ServeLoop loop(explorer, server, so, progress);
        std::atomic<bool> stop{false};
        progress << "serve bench: N = " << o.n << ", " << o.width << "x" << o.height
                 << ", the explorer on 127.0.0.1:" << server.port() << std::endl;
        std::thread driver([&] { drive(o, server.port(), so.token, loop, stop, m, progress); });
        loop.run([&] { return stop.load(); });
        driver.join();
        server.stop();
    }
    if (!m.error.empty()) throw std::runtime_error("serve bench: " + m.error);
    nlohmann::json j;
    j["case"] = "serve";
    j["n"] = o.n;
    j["size"] = std::to_string(o.width) + "x" + std::to_string(o.height);
    j["jpeg_quality"] = o.jpeg_quality;
    j["frame_cap_per_s"] = o.fps;
    double load[3] = {0, 0, 0};
    if (getloadavg(load, 3) == 3) j["load_average_1min"] = load[0];
    j["llvmpipe_threads"] = llvmpipe_threads();
    const char* lp = std::getenv("LP_NUM_THREADS");
    j["LP_NUM_THREADS"] = lp != nullptr ? nlohmann::json(lp) : nlohmann::json(nullptr);
    j["frames"] = m.frames;
    j["clicks"] = m.clicks;
    // An even number of clicks on play/pause leaves it playing: each click reached the UI.
    j["clicks"]["playing_after"] = explorer.state().playing;
    return j;
}

}  // namespace vg::app::explore
