#pragma once
// The last few collisions of every disk, kept by the explorer (the engine keeps no history): an
// observer of the engine's collision records, on the engine thread, for the disk inspector.

#include <array>
#include <cstdint>
#include <vector>

#include "engine/event_observer.hpp"
#include "engine/event_records.hpp"

namespace vg::app::explore {

struct DiskCollision {
    double time = 0.0;
    std::uint32_t partner = 0;
    double alpha_1d = 0.0;  // -v'_12,x / v_12,x, eq. (9); NaN when v_12,x = 0
};

class CollisionHistory : public EventObserver {
  public:
    static constexpr std::size_t kKept = 4;  // per disk

    explicit CollisionHistory(std::size_t disks) : ring_(disks), next_(disks, 0), count_(disks, 0) {}

    void on_collision(const CollisionRecord& c) override;

    // Disk i's kept collisions, newest first.
    std::vector<DiskCollision> of(std::uint32_t i) const;

  private:
    void add(std::uint32_t i, const DiskCollision& c);
    std::vector<std::array<DiskCollision, kKept>> ring_;
    std::vector<std::uint8_t> next_, count_;
};

}  // namespace vg::app::explore
