#include "app/compare/trajectory_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "app/number_format.hpp"

namespace vg::app::compare {

double minimum_image(double d, double period) {
    if (!(period > 0)) return d;
    d -= period * std::round(d / period);
    return d;
}

namespace {

bool same_bits(const void* a, const void* b, std::size_t bytes) {
    return std::memcmp(a, b, bytes) == 0;
}

void keep_largest(LargestDifference& l, double value, std::size_t disk) {
    if (value > l.value) l = {value, disk};
}

}  // namespace

FrameComparison compare_frames(const Snapshot& a, const Snapshot& b) {
    FrameComparison c;
    c.disks = a.size();
    c.time_a = a.time;
    c.time_b = b.time;
    c.collisions_a = a.counters.collisions;
    c.collisions_b = b.counters.collisions;
    c.walls = std::max(std::abs(b.wall_y[0] - a.wall_y[0]), std::abs(b.wall_y[1] - a.wall_y[1]));
    const bool periodic_y = a.bottom == WallKind::Periodic;
    double sum_squares = 0.0;
    for (std::size_t i = 0; i < c.disks; ++i) {
        const double dx = minimum_image(b.position[i].x - a.position[i].x, a.lx);
        const double dy = periodic_y ? minimum_image(b.position[i].y - a.position[i].y, a.ly)
                                     : b.position[i].y - a.position[i].y;
        const double d2 = dx * dx + dy * dy;
        sum_squares += d2;
        keep_largest(c.displacement, std::sqrt(d2), i);
        keep_largest(c.velocity,
                     std::hypot(b.velocity[i].x - a.velocity[i].x, b.velocity[i].y - a.velocity[i].y), i);
        keep_largest(c.spin, std::abs(b.omega[i] - a.omega[i]), i);
        const bool same = same_bits(&a.position[i], &b.position[i], sizeof(Vec2)) &&
                          same_bits(&a.velocity[i], &b.velocity[i], sizeof(Vec2)) &&
                          same_bits(&a.omega[i], &b.omega[i], sizeof(double));
        if (!same) ++c.disks_differing;
        if (a.species_of[i] != b.species_of[i]) c.same_species = false;
    }
    c.rms_displacement = c.disks > 0 ? std::sqrt(sum_squares / static_cast<double>(c.disks)) : 0.0;
    c.identical = c.disks_differing == 0 && c.same_species && same_bits(&a.time, &b.time, sizeof(double)) &&
                  same_bits(a.wall_y, b.wall_y, sizeof a.wall_y) && c.collisions_a == c.collisions_b;
    return c;
}

std::string comparability_problem(const TrajectoryReader& a, const TrajectoryReader& b) {
    if (a.size() != b.size()) {
        return "the trajectories hold different numbers of disks (" + std::to_string(a.size()) + " and " +
               std::to_string(b.size()) + "): compare frames of runs of the same N";
    }
    const Snapshot fa = a.frame(0), fb = b.frame(0);
    if (fa.lx != fb.lx || fa.ly != fb.ly) {
        return "the boxes differ (" + significant(fa.lx, 6) + " x " + significant(fa.ly, 6) + " and " +
               significant(fb.lx, 6) + " x " + significant(fb.ly, 6) +
               "): compare frames of runs in the same box";
    }
    if ((fa.bottom == WallKind::Periodic) != (fb.bottom == WallKind::Periodic)) {
        return "one box is periodic in y and the other has walls: compare frames of runs with the same "
               "boundaries";
    }
    return {};
}

std::string checksums_incomparable(const TrajectoryReader& a, const TrajectoryReader& b) {
    if (a.format() != b.format())
        return "trajectory formats " + std::to_string(a.format()) + " and " + std::to_string(b.format());
    if (a.precision() != b.precision()) return "one file stores single precision, the other double";
    if (a.has_spin() != b.has_spin()) return "one file stores spins, the other none";
    return {};
}

std::optional<std::uint64_t> first_differing_frame(const TrajectoryReader& a, const TrajectoryReader& b) {
    const std::uint64_t common = std::min(a.frames(), b.frames());
    for (std::uint64_t k = 0; k < common; ++k)
        if (a.checksum(k) != b.checksum(k)) return k;
    return std::nullopt;
}

bool frames_agree(const FrameComparison& c, double tolerance) {
    if (tolerance == 0.0) return c.identical;
    return c.time_a == c.time_b && c.same_species && c.displacement.value <= tolerance &&
           c.velocity.value <= tolerance && c.spin.value <= tolerance && c.walls <= tolerance;
}

}  // namespace vg::app::compare
