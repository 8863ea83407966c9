// The cell list (engine/internal/cell_grid.hpp): cells no smaller than a diameter, membership
// kept in per-cell lists, and the neighbourhoods the pair scans read, periodic images included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <tuple>
#include <vector>

#include "engine/rng.hpp"
#include "engine/vec2.hpp"
#include "internal/cell_grid.hpp"

namespace {

// A neighbour cell as the scan sees it: the cell and where its image sits relative to the centre
// cell, in whole cells (offset of the image's centre from the centre cell's centre).
using Seen = std::tuple<std::uint32_t, long, long>;

vg::Vec2 centre(const vg::CellGrid& g, std::uint32_t cell) {
    const std::uint32_t x = g.cx(cell), y = g.cy(cell);
    return {0.5 * (g.x_lo(x) + g.x_hi(x)), 0.5 * (g.y_lo(y) + g.y_hi(y))};
}

Seen seen_from(const vg::CellGrid& g, std::uint32_t from, std::uint32_t cell, vg::CellOffset shift) {
    const vg::Vec2 c = centre(g, cell), o = centre(g, from);
    return {cell, std::lround((c.x + shift.x - o.x) / g.cell_width()),
            std::lround((c.y + shift.y - o.y) / g.cell_height())};
}

std::set<Seen> neighbourhood(const vg::CellGrid& g, std::uint32_t x, std::uint32_t y) {
    std::uint32_t cells[9];
    vg::CellOffset shift[9];
    const int n = g.neighbourhood(x, y, cells, shift);
    std::set<Seen> out;
    for (int k = 0; k < n; ++k) out.insert(seen_from(g, g.index(x, y), cells[k], shift[k]));
    EXPECT_EQ(out.size(), static_cast<std::size_t>(n)) << "a cell image listed twice";
    return out;
}

struct Box {
    double lx, y_min, y_max;
    bool periodic_y;
};

}  // namespace

TEST(CellGrid, CellsAreNoSmallerThanTheLargestDiameterAndTileTheBox) {
    for (const Box b : {Box{10.0, 0.0, 7.0, false}, Box{3.0, -0.4, 12.4, false}, Box{2.5, 0.0, 2.5, true}}) {
        vg::CellGrid g;
        g.build(b.lx, b.y_min, b.y_max, b.periodic_y, 1.0, 0.3, 10);
        EXPECT_GE(g.cell_width(), 1.0);
        EXPECT_GE(g.cell_height(), 1.0);
        EXPECT_DOUBLE_EQ(g.x_lo(0), 0.0);
        EXPECT_DOUBLE_EQ(g.x_hi(g.nx() - 1), b.lx);
        EXPECT_DOUBLE_EQ(g.y_lo(0), b.y_min);
        EXPECT_DOUBLE_EQ(g.y_hi(g.ny() - 1), b.y_max);
        for (std::uint32_t x = 0; x + 1 < g.nx(); ++x) EXPECT_EQ(g.x_hi(x), g.x_lo(x + 1));
        for (std::uint32_t y = 0; y + 1 < g.ny(); ++y) EXPECT_EQ(g.y_hi(y), g.y_lo(y + 1));
    }
}

TEST(CellGrid, ADiskIsInExactlyOneCellsListTheCellOfItsPosition) {
    vg::CellGrid g;
    const std::uint32_t n = 500;
    g.build(20.0, -0.5, 15.5, false, 1.0, 1.4, n);
    vg::Rng rng(17);
    std::vector<std::uint32_t> cell_of(n);
    std::vector<vg::Vec2> r(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        r[i] = {20.0 * rng.uniform(), -0.5 + 16.0 * rng.uniform()};
        cell_of[i] = g.cell_at(r[i]);
        g.insert(i, cell_of[i]);
    }
    // Move a third of them to the cell of a new position, as crossings do.
    for (std::uint32_t i = 0; i < n; i += 3) {
        g.remove(i, cell_of[i]);
        r[i] = {20.0 * rng.uniform(), -0.5 + 16.0 * rng.uniform()};
        cell_of[i] = g.cell_at(r[i]);
        g.insert(i, cell_of[i]);
    }
    std::vector<int> times_listed(n, 0);
    for (std::uint32_t c = 0; c < g.nx() * g.ny(); ++c)
        for (std::uint32_t i = g.head(c); i != g.end(); i = g.next(i)) {
            ++times_listed[i];
            EXPECT_EQ(c, cell_of[i]) << "disk " << i;
            EXPECT_GE(r[i].x, g.x_lo(g.cx(c)));
            EXPECT_LT(r[i].x, g.x_hi(g.cx(c)));
            EXPECT_GE(r[i].y, g.y_lo(g.cy(c)));
            EXPECT_LT(r[i].y, g.y_hi(g.cy(c)));
        }
    for (std::uint32_t i = 0; i < n; ++i) {
        EXPECT_EQ(times_listed[i], 1) << "disk " << i;
        EXPECT_TRUE(g.contains(cell_of[i], i));
    }
}

TEST(CellGrid, NeighbourhoodIsTheThreeByThreeBlockWithPeriodicImagesAndNothingBeyondAWall) {
    for (const bool periodic_y : {false, true}) {
        vg::CellGrid g;
        g.build(6.0, 0.0, 5.0, periodic_y, 1.0, 1.0, 1);
        for (std::uint32_t y = 0; y < g.ny(); ++y)
            for (std::uint32_t x = 0; x < g.nx(); ++x) {
                std::set<Seen> want;
                for (long dy = -1; dy <= 1; ++dy) {
                    const long yy = static_cast<long>(y) + dy;
                    if (!periodic_y && (yy < 0 || yy >= static_cast<long>(g.ny()))) continue;
                    const long ny = static_cast<long>(g.ny()), nx = static_cast<long>(g.nx());
                    for (long dx = -1; dx <= 1; ++dx) {
                        const long xx = (static_cast<long>(x) + dx + nx) % nx;
                        want.insert({g.index(static_cast<std::uint32_t>(xx),
                                             static_cast<std::uint32_t>((yy + ny) % ny)),
                                     dx, dy});
                    }
                }
                EXPECT_EQ(neighbourhood(g, x, y), want) << "cell (" << x << ", " << y << ")";
                // The cell-number overload agrees with the column/row one.
                std::uint32_t a[9], b[9];
                vg::CellOffset sa[9], sb[9];
                const int na = g.neighbourhood(g.index(x, y), a, sa);
                ASSERT_EQ(na, g.neighbourhood(x, y, b, sb));
                for (int k = 0; k < na; ++k) EXPECT_EQ(a[k], b[k]);
            }
    }
}

TEST(CellGrid, EnteringIsTheFarColumnOrRowOfTheNewNeighbourhoodEvenOnTwoCellGrids) {
    // A box two cells wide and high (periodic): a neighbourhood meets a cell twice, at two offsets.
    for (const Box b : {Box{7.0, 0.0, 6.0, false}, Box{7.0, 0.0, 6.0, true}, Box{2.5, 0.0, 2.5, true}}) {
        vg::CellGrid g;
        g.build(b.lx, b.y_min, b.y_max, b.periodic_y, 1.0, 1.0, 1);
        const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (std::uint32_t y = 0; y < g.ny(); ++y)
            for (std::uint32_t x = 0; x < g.nx(); ++x)
                for (const auto& d : steps) {
                    std::set<Seen> want;
                    for (const Seen& s : neighbourhood(g, x, y))
                        if ((d[0] != 0 && std::get<1>(s) == d[0]) || (d[1] != 0 && std::get<2>(s) == d[1]))
                            want.insert(s);
                    std::uint32_t cells[3];
                    vg::CellOffset shift[3];
                    const int n = g.entering(x, y, d[0], d[1], cells, shift);
                    std::set<Seen> got;
                    for (int k = 0; k < n; ++k) got.insert(seen_from(g, g.index(x, y), cells[k], shift[k]));
                    EXPECT_EQ(got, want) << "cell (" << x << ", " << y << ") step (" << d[0] << ", " << d[1]
                                         << "), grid " << g.nx() << " x " << g.ny();
                }
    }
}
