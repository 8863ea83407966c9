#include "app/resource_limits.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "app/cli_errors.hpp"
#include "app/make_world.hpp"
#include "app/run/times.hpp"

namespace vg::app {
namespace {

std::string num(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", x);
    return text;
}

std::string gigabytes(double bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f GB", bytes / 1e9);
    return text;
}

// Bytes of the process's address space now (VmSize), 0 if unknown.
double current_virtual_bytes() {
    std::ifstream statm("/proc/self/statm");
    double pages = 0.0;
    if (!(statm >> pages)) return 0.0;
    return pages * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

double largest_diameter(const WorldDef& r) {
    double d = 0.0;
    for (const auto& s : r.species) d = std::max(d, s.diameter);
    return d;
}

// Bytes per disk of the renderer's side: the snapshot queue (position, velocity, spin, species),
// the trails and the instance buffers handed to GL (a CPU copy and llvmpipe's).
constexpr double kSnapshotBytesPerDisk = 44.0;
constexpr double kInstanceBytesPerDisk = 2.0 * 32.0;
// llvmpipe, its threads and the compiled shaders, measured with `vibrogas render` of 20 disks
// (VmPeak about 380 MB on Mesa 22.3, most of it thread stacks and the JIT's reservations).
constexpr double kGlStackBytes = 450e6;

}  // namespace

std::size_t memory_available_to_process() {
    double limit = static_cast<double>(physical_memory());
    rlimit as{};
    if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
        const double cap = static_cast<double>(as.rlim_cur) - current_virtual_bytes();
        limit = limit > 0.0 ? std::min(limit, std::max(cap, 1.0)) : std::max(cap, 1.0);
    }
    return static_cast<std::size_t>(std::max(limit, 0.0));
}

double estimated_bytes(const RunFile& run, const WorldDef& r, const RenderCost* render) {
    const double n = static_cast<double>(r.n_total);
    const double ns = static_cast<double>(r.species.size());
    const ObservablesDef& o = run.observables;
    // Profiles: ~40 columns per species and the total, per bin, per block and running sums.
    const double profiles = 8.0 * 40.0 * (ns + 1.0) * o.bins * (run.average.blocks + 4.0);
    // Velocity PDFs per slice and species, restitution histograms per g_x window.
    const double pdfs = 8.0 * o.pdf_bins * (o.cx_slices + o.cy_slices + 4.0) * (ns + 1.0) * 4.0 +
                        8.0 * 4096.0 * (static_cast<double>(o.gx.size()) + 4.0);
    double bytes = kBytesPerDisk * n + kSnapshotBytesPerDisk * n + profiles + pdfs;
    if (render) {
        const double frame = 4.0 * render->width * render->height;
        bytes += n * (kSnapshotBytesPerDisk * (render->queue + 3.0) + kInstanceBytesPerDisk) + frame * 16.0 +
                 kGlStackBytes;
    }
    return bytes;
}

void require_simulable(const RunFile& run, std::size_t available_bytes, const RenderCost* render) {
    const WorldDef r = resolve(run.world);
    const double d = largest_diameter(r);
    // --- precision of positions
    const double side = std::max(r.lx, r.ly) / d;
    if (!(side <= kLargestBoxInDiameters)) {
        throw UsageError(
            "box: its side is " + num(side) + " disk diameters (eta0 = " + num(packing_fraction(r)) + ", " +
            std::to_string(r.n_total) + " disks), beyond the limit of " + num(kLargestBoxInDiameters) +
            " at which double-precision positions still resolve the overlap tolerance; raise "
            "box.eta0 or shrink box.lx / box.ly");
    }
    // --- memory
    const double need = estimated_bytes(run, r, render);
    if (available_bytes > 0 && need > static_cast<double>(available_bytes)) {
        throw UsageError(std::string("memory: ") + std::to_string(r.n_total) + " disks" +
                         (render ? " and the renderer" : "") + " need about " + gigabytes(need) +
                         ", more than the " + gigabytes(static_cast<double>(available_bytes)) +
                         " this process may use (physical memory, ulimit -v); lower particles.n" +
                         (render ? " or --size" : ""));
    }
    // --- time scales: the work asked for, in events, at the fastest rate the gas can have
    const RunTimes t = run_times(run, r);
    const double v = driving_speed(r);
    const double n = static_cast<double>(r.n_total);
    const double collision_rate = n / (2.0 * t.tau);  // pair collisions per unit time
    // Under gravity a disk bounces on the floor every 2 v / g at speed v.
    const double bounce_rate = r.gravity > 0.0 ? n * r.gravity / (2.0 * v) : 0.0;
    const double rate = collision_rate + bounce_rate;
    const double by_time = run.average.time > 0.0 || run.average.collisions == 0
                               ? (run.average.time > 0.0 ? run.average.time : 40000.0)
                               : 0.0;
    const double span = render ? render->simulated_time : t.max_time + by_time;
    const double events = rate * span + (render ? 0.0 : static_cast<double>(run.average.collisions));
    if (!(events <= kMostCollisions)) {
        const bool gravity_bound = bounce_rate > collision_rate;
        throw UsageError(
            "time scales: this run asks for about " + num(events) + " events, beyond the limit of " +
            num(kMostCollisions) + " (days of computing): " +
            (gravity_bound
                 ? "gravity = " + num(r.gravity) + " makes a disk at speed " + num(v) +
                       " bounce on the floor every " + num(2.0 * v / r.gravity) + " time units; lower gravity"
                 : "the mean free time is " + num(t.tau) + " at the driving speed " + num(v) +
                       ", and the run lasts " + num(span) + " time units" +
                       (render ? "; lower --duration, --frame-dt or --start"
                               : "; lower the wall speed or temperature, or set average.time (or "
                                 "average.collisions) and steady.max_time to match")));
    }
}

}  // namespace vg::app
