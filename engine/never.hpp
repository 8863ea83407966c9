#pragma once
// kNever: the time of an event that never happens (+infinity). Every predictor returns it for "no
// contact", the calendar keys an idle slot with it, and comparisons with it need no special case.

#include <limits>

namespace vg {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

}  // namespace vg
