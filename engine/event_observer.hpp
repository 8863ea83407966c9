#pragma once
// EventObserver: the interface through which a World hands each resolved event to measurements.

#include "engine/event_records.hpp"

namespace vg {

// Non-owning listener: the World calls it for each event; the caller keeps it alive while
// registered. Calls happen on the thread that advances the World.
class EventObserver {
  public:
    virtual ~EventObserver() = default;
    virtual void on_collision(const CollisionRecord&) {}
    virtual void on_wall(const WallRecord&) {}
};

}  // namespace vg
