#include "engine/internal/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace vg {
namespace {

// Counts are capped (cells only grow past the cap) so a huge box cannot overflow the conversion;
// run files that large are refused first by their memory estimate (app/resource_limits.hpp).
constexpr double kMostCellsAlong = 1 << 30;

std::uint32_t cells_along(double length, double side_min, double side_target, std::uint32_t at_least) {
    const auto most = static_cast<std::uint32_t>(std::min(std::floor(length / side_min), kMostCellsAlong));
    const auto wanted = static_cast<std::uint32_t>(
        std::min(std::floor(length / std::max(side_min, side_target)), kMostCellsAlong));
    return std::max(std::min(at_least, most), std::max<std::uint32_t>(wanted, 1));
}

}  // namespace

void CellGrid::build(double lx, double y_min, double y_max, bool periodic_y, double side_min,
                     double side_target, std::size_t n) {
    const double ly = y_max - y_min;
    lx_ = lx;
    ly_ = ly;
    y0_ = y_min;
    periodic_y_ = periodic_y;
    // Periodic directions get three cells where they fit, so a neighbourhood seldom holds a cell twice.
    // Fewer (a box 3 diameters wide can round down to 2 cells) are still exact: neighbourhoods and
    // the entering row are built per periodic image, so a cell met twice is met at two offsets.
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
    CellOffset unused[9];
    return neighbourhood(cell, out, unused);
}

CellGrid::Axes CellGrid::axes(std::uint32_t x, std::uint32_t y) const {
    Axes a{};
    a.xs[0] = x == 0 ? nx_ - 1 : x - 1;
    a.xs[1] = x;
    a.xs[2] = x + 1 == nx_ ? 0 : x + 1;
    a.sx[0] = x == 0 ? -lx_ : 0.0;
    a.sx[1] = 0.0;
    a.sx[2] = x + 1 == nx_ ? lx_ : 0.0;
    a.ys[1] = y;
    a.sy[1] = 0.0;
    a.row_ok[1] = true;
    if (periodic_y_) {
        a.ys[0] = y == 0 ? ny_ - 1 : y - 1;
        a.sy[0] = y == 0 ? -ly_ : 0.0;
        a.ys[2] = y + 1 == ny_ ? 0 : y + 1;
        a.sy[2] = y + 1 == ny_ ? ly_ : 0.0;
        a.row_ok[0] = a.row_ok[2] = true;
    } else {
        a.ys[0] = y - 1;  // unused when y == 0
        a.ys[2] = y + 1;
        a.sy[0] = a.sy[2] = 0.0;
        a.row_ok[0] = y > 0;
        a.row_ok[2] = y + 1 < ny_;
    }
    return a;
}

int CellGrid::neighbourhood(std::uint32_t cell, std::uint32_t out[9], CellOffset shift[9]) const {
    return neighbourhood(cx(cell), cy(cell), out, shift);
}

int CellGrid::neighbourhood(std::uint32_t x, std::uint32_t y, std::uint32_t out[9],
                            CellOffset shift[9]) const {
    if (interior(x, y)) {
        const std::uint32_t c = index(x, y);
        const std::uint32_t rows[3] = {c - nx_, c, c + nx_};
        for (int r = 0; r < 3; ++r)
            for (int d = 0; d < 3; ++d) {
                out[3 * r + d] = rows[r] + static_cast<std::uint32_t>(d) - 1;
                shift[3 * r + d] = {0.0, 0.0};
            }
        return 9;
    }
    const Axes a = axes(x, y);
    int k = 0;
    for (int r = 0; r < 3; ++r) {
        if (!a.row_ok[r]) continue;
        for (int c = 0; c < 3; ++c) {
            shift[k] = {a.sx[c], a.sy[r]};
            out[k++] = index(a.xs[c], a.ys[r]);
        }
    }
    return k;
}

int CellGrid::entering(std::uint32_t x, std::uint32_t y, int dx, int dy, std::uint32_t out[3],
                       CellOffset shift[3]) const {
    if (interior(x, y)) {
        const std::uint32_t c = index(x, y);
        // The far column (x + dx, rows y-1..y+1) or the far row (y + dy, columns x-1..x+1).
        const std::uint32_t centre =
            dx != 0 ? c + static_cast<std::uint32_t>(dx) : c + (dy > 0 ? nx_ : 0u - nx_);
        const std::uint32_t step = dx != 0 ? nx_ : 1u;
        for (int k = 0; k < 3; ++k) {
            out[k] = centre + static_cast<std::uint32_t>(k - 1) * step;
            shift[k] = {0.0, 0.0};
        }
        return 3;
    }
    const Axes a = axes(x, y);
    int k = 0;
    if (dx != 0) {
        const int c = dx > 0 ? 2 : 0;
        for (int r = 0; r < 3; ++r) {
            if (!a.row_ok[r]) continue;
            shift[k] = {a.sx[c], a.sy[r]};
            out[k++] = index(a.xs[c], a.ys[r]);
        }
    } else {
        const int r = dy > 0 ? 2 : 0;
        if (!a.row_ok[r]) return 0;
        for (int c = 0; c < 3; ++c) {
            shift[k] = {a.sx[c], a.sy[r]};
            out[k++] = index(a.xs[c], a.ys[r]);
        }
    }
    return k;
}

}  // namespace vg
