#pragma once
// Error bars from block averages: the blocks are long compared with the correlation time, so their
// values are treated as independent samples of the mean.

#include <vector>

namespace vg::obs {

// Standard error of the mean of the finite entries of v: sqrt(sum (v_k - mean)^2 / (n (n - 1))).
// NaN when fewer than two finite entries exist.
double standard_error(const std::vector<double>& v);

double mean_of(const std::vector<double>& v);  // mean of the finite entries (NaN if none)

}  // namespace vg::obs
