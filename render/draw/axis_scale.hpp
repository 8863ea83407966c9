#pragma once
// How a plot axis is scaled and ticked (issue 14: "every panel can be read on its own", "honest
// autoscale"): pure functions, no drawing.
//
// Ticks: nice steps (1, 2 or 5 x 10^k), at least three labelled ticks on every axis. A narrow
// range between two steps (P_yy at 0.085..0.1 in a panel with room for three labels: step 0.005
// gives four, 0.01 only 0.09 and 0.1) is widened to whole steps where the axis may move
// (0.08..0.1: 0.08, 0.09, 0.1), rather than drawn with one or two labels.
//
// Autoscale: an axis scaled to its data leaves out the points that carry little weight (a wall
// slice visited by a handful of disks, whose gamma of 12-20 squashed a bulk gamma of 0.7 into a
// line): those below kMinWeightShare of the median weight, and those beyond the far-out fences
// Q1 - 3 IQR, Q3 + 3 IQR of the others unless they weigh at least the median. The plot marks the
// points it leaves off scale at the axis edge instead of hiding them.

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace vg::render {

struct AxisTicks {
    double lo = 0.0, hi = 1.0;   // the axis range: the one asked for, widened to whole steps if need be
    double step = 0.0;           // 0 when there are no ticks (an empty or non-finite range)
    std::vector<double> values;  // ticks in [lo, hi], ascending
};

// Linear ticks for [lo, hi] with between min_count and max_count of them (max_count below
// min_count counts as min_count). The densest nice step whose ticks inside [lo, hi] number
// min_count..max_count; if there is none, the densest whose ticks number so once the ends that
// may move (widen_lo, widen_hi) are widened to the step's multiples; if there is none either, the
// step giving the fewest ticks that are still at least min_count.
AxisTicks nice_ticks(double lo, double hi, int min_count, int max_count, bool widen_lo = true,
                     bool widen_hi = true);

// Tick labels along an axis: where each lands and whether neighbours collide ("0 0.050.1" in a
// narrow P_yy panel). A label is an interval [lo, hi] of pixels along the axis (its width on an x
// axis, its height on a y axis).
struct LabelSpan {
    float lo = 0.0f, hi = 0.0f;
};

// Labels of these extents centred on these pixel positions (ascending), each shifted to stay inside
// [room_lo, room_hi] where it fits there (a label wider than the room stays centred).
std::vector<LabelSpan> place_labels(const std::vector<float>& centres, const std::vector<float>& extents,
                                    float room_lo, float room_hi);

// Whether two neighbouring labels (ascending, as place_labels gives them) are less than `gap` apart.
bool labels_collide(const std::vector<LabelSpan>& spans, float gap);

// Points with less than this share of the median weight never set an autoscaled range.
constexpr double kMinWeightShare = 0.2;

// Which of the points `values` (weights `weights`: the same length, or empty for all alike) set
// an autoscaled range, by the rule of the design note. Non-finite values set nothing.
std::vector<bool> carries_weight(const std::vector<double>& values, const std::vector<double>& weights);

// The smallest and largest of the values that carry weight; nullopt when none does.
std::optional<std::pair<double, double>> weighted_extent(const std::vector<double>& values,
                                                         const std::vector<double>& weights);

}  // namespace vg::render
