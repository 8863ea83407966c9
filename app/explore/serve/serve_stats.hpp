#pragma once
// Where the time of a served frame goes, stage by stage (draw, compare, encode), as wall time and
// as the CPU time of the thread doing it. On a shared machine the wall times mostly say how busy
// the neighbours are; the CPU times are what a frame costs. `vibrogas bench --case serve` prints
// them beside the rates a real client sees (app/explore/serve/serve_bench.hpp).

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdint>

namespace vg::app::explore {

inline double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

struct StageTime {
    std::uint64_t count = 0;
    double wall_ms = 0, cpu_ms = 0;
    // The slowest call, and the most CPU one took: a stall shows here, not in the mean (a draw that
    // compiles a new llvmpipe shader variant takes 50-250 ms of the UI thread's CPU).
    double worst_wall_ms = 0, worst_cpu_ms = 0;
};

// Adds the wall and thread-CPU time of its own lifetime to a StageTime.
class StageTimer {
  public:
    explicit StageTimer(StageTime& into)
        : into_(into), wall0_(std::chrono::steady_clock::now()), cpu0_(thread_cpu_ms()) {}
    ~StageTimer() {
        into_.count += 1;
        const double wall =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0_).count();
        into_.wall_ms += wall;
        into_.worst_wall_ms = std::max(into_.worst_wall_ms, wall);
        const double cpu = thread_cpu_ms() - cpu0_;
        into_.cpu_ms += cpu;
        into_.worst_cpu_ms = std::max(into_.worst_cpu_ms, cpu);
    }
    StageTimer(const StageTimer&) = delete;
    StageTimer& operator=(const StageTimer&) = delete;

  private:
    StageTime& into_;
    std::chrono::steady_clock::time_point wall0_;
    double cpu0_;
};

// The encoder thread's account (FramePublisher::stats()).
struct PublishStats {
    std::uint64_t offered = 0;    // UI frames handed over
    std::uint64_t replaced = 0;   // handed over, then replaced by a newer one before it was taken
    std::uint64_t unchanged = 0;  // the same pixels as the frame before: no encode, only the input number
    StageTime compare;            // the pixel comparison with the frame before
    StageTime encode;             // JPEG (libjpeg-turbo)
    std::uint64_t jpeg_bytes = 0;
};

}  // namespace vg::app::explore
