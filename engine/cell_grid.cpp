#include "engine/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace vg {
namespace {

std::uint32_t cells_along(double length, double side_min, double side_target, std::uint32_t at_least) {
    const auto most = static_cast<std::uint32_t>(std::floor(length / side_min));
    const auto wanted = static_cast<std::uint32_t>(std::floor(length / std::max(side_min, side_target)));
    return std::max(std::min(at_least, most), std::max<std::uint32_t>(wanted, 1));
}

}  // namespace

void CellGrid::build(double lx, double y_min, double y_max, bool periodic_y, double side_min, double side_target,
                     std::size_t n) {
    const double ly = y_max - y_min;
    lx_ = lx;
    ly_ = ly;
    y0_ = y_min;
    periodic_y_ = periodic_y;
    // Periodic directions need three distinct cells so the 3x3 neighbourhood has no repeats.
    nx_ = cells_along(lx, side_min, side_target, 3);
    ny_ = cells_along(ly, side_min, side_target, periodic_y ? 3 : 1);
    cw_ = lx / nx_;
    ch_ = ly / ny_;
    lists_.reset(static_cast<std::size_t>(nx_) * ny_, n);
}

std::uint32_t CellGrid::cell_at(Vec2 r) const {
    auto x = static_cast<std::int64_t>(std::floor(r.x / cw_));
    auto y = static_cast<std::int64_t>(std::floor((r.y - y0_) / ch_));
    x = std::clamp<std::int64_t>(x, 0, nx_ - 1);
    y = std::clamp<std::int64_t>(y, 0, ny_ - 1);
    return index(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
}

int CellGrid::neighbourhood(std::uint32_t cell, std::uint32_t out[9]) const {
    Vec2 unused[9];
    return neighbourhood(cell, out, unused);
}

int CellGrid::neighbourhood(std::uint32_t cell, std::uint32_t out[9], Vec2 shift[9]) const {
    const std::uint32_t x = cx(cell), y = cy(cell);
    const std::uint32_t xs[3] = {x == 0 ? nx_ - 1 : x - 1, x, x + 1 == nx_ ? 0 : x + 1};
    const double sx[3] = {x == 0 ? -lx_ : 0.0, 0.0, x + 1 == nx_ ? lx_ : 0.0};
    std::uint32_t ys[3];
    double sy[3];
    int nyn = 0;
    if (periodic_y_) {
        ys[nyn] = y == 0 ? ny_ - 1 : y - 1;
        sy[nyn++] = y == 0 ? -ly_ : 0.0;
        ys[nyn] = y;
        sy[nyn++] = 0.0;
        ys[nyn] = y + 1 == ny_ ? 0 : y + 1;
        sy[nyn++] = y + 1 == ny_ ? ly_ : 0.0;
    } else {
        if (y > 0) {
            ys[nyn] = y - 1;
            sy[nyn++] = 0.0;
        }
        ys[nyn] = y;
        sy[nyn++] = 0.0;
        if (y + 1 < ny_) {
            ys[nyn] = y + 1;
            sy[nyn++] = 0.0;
        }
    }
    int k = 0;
    for (int a = 0; a < nyn; ++a)
        for (int b = 0; b < 3; ++b) {
            shift[k] = {sx[b], sy[a]};
            out[k++] = index(xs[b], ys[a]);
        }
    return k;
}

}  // namespace vg
