#include "app/explore/collision_history.hpp"

#include <cmath>
#include <limits>

namespace vg::app::explore {

void CollisionHistory::on_collision(const CollisionRecord& c) {
    const double g = c.v_i_pre.x - c.v_j_pre.x, gp = c.v_i_post.x - c.v_j_post.x;
    // alpha_1d is symmetric in the pair: both disks see the same value.
    const double a = g != 0.0 ? -gp / g : std::numeric_limits<double>::quiet_NaN();
    add(c.i, {c.time, c.j, a});
    add(c.j, {c.time, c.i, a});
}

void CollisionHistory::add(std::uint32_t i, const DiskCollision& c) {
    if (i >= ring_.size()) return;
    ring_[i][next_[i]] = c;
    next_[i] = static_cast<std::uint8_t>((next_[i] + 1) % kKept);
    if (count_[i] < kKept) ++count_[i];
}

std::vector<DiskCollision> CollisionHistory::of(std::uint32_t i) const {
    std::vector<DiskCollision> out;
    if (i >= ring_.size()) return out;
    for (std::size_t k = 1; k <= count_[i]; ++k) out.push_back(ring_[i][(next_[i] + kKept - k) % kKept]);
    return out;
}

}  // namespace vg::app::explore
