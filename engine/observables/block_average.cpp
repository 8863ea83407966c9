#include "engine/observables/block_average.hpp"

#include <cmath>
#include <limits>

namespace vg::obs {

double mean_of(const std::vector<double>& v) {
    double sum = 0.0;
    int n = 0;
    for (double x : v) {
        if (std::isfinite(x)) {
            sum += x;
            ++n;
        }
    }
    return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

double standard_error(const std::vector<double>& v) {
    const double m = mean_of(v);
    double ss = 0.0;
    int n = 0;
    for (double x : v) {
        if (std::isfinite(x)) {
            ss += (x - m) * (x - m);
            ++n;
        }
    }
    if (n < 2) return std::numeric_limits<double>::quiet_NaN();
    return std::sqrt(ss / (static_cast<double>(n) * static_cast<double>(n - 1)));
}

}  // namespace vg::obs
