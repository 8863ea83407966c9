#pragma once
// Cell list for neighbour search.
//
// Design note. The box is cut into nx x ny cells no smaller than the largest diameter, so a
// particle can only touch particles in its own and the 8 surrounding cells before it leaves its
// cell; leaving is itself an event (a cell crossing), after which the row or column of cells that
// comes into reach is scanned (entering(); dynamics.hpp says why that suffices).
// In dilute gases (the paper's eta0 = 0.015-0.04) one-diameter cells would make crossings outnumber
// collisions many times over, so the side is chosen for a target mean occupancy instead. Measured
// (bench, N = 500 vibrated, 10^4 at eta 0.05 and 0.3): about half a disk per cell is best; more
// occupancy saves crossings but costs more in pair tests (re-measured with partial rescans: still best).
// Cells hold intrusive doubly linked lists so insertion and removal are O(1) with no allocation. x is always
// periodic; y is periodic or bounded by walls. Membership is decided by the crossing events, never
// recomputed from positions, so rounding cannot make a particle disappear from its neighbourhood.

#include <cstdint>
#include <type_traits>
#include <vector>

#include "engine/assert.hpp"
#include "engine/internal/intrusive_lists.hpp"
#include "engine/vec2.hpp"

namespace vg {

// Periodic offset of a neighbour cell: add it to a position there to get the image next to the
// centre cell. No default member values, so the per-event arrays of them cost no stores.
struct CellOffset {
    double x, y;
};
static_assert(std::is_trivially_default_constructible_v<CellOffset>, "arrays of offsets cost no stores");

class CellGrid {
  public:
    // Cells cover [0, lx) x [y_min, y_max); side_min: smallest allowed cell side (largest
    // diameter); side_target: wanted side. A sinusoidal wall can dip below y = 0, hence y_min.
    void build(double lx, double y_min, double y_max, bool periodic_y, double side_min, double side_target,
               std::size_t n);

    std::uint32_t nx() const { return nx_; }
    std::uint32_t ny() const { return ny_; }
    double cell_width() const { return cw_; }
    double cell_height() const { return ch_; }
    std::uint32_t cell_at(Vec2 r) const;  // for initial insertion only
    std::uint32_t cx(std::uint32_t cell) const { return cell % nx_; }
    std::uint32_t cy(std::uint32_t cell) const { return cell / nx_; }
    std::uint32_t index(std::uint32_t x, std::uint32_t y) const { return y * nx_ + x; }
    double x_lo(std::uint32_t x) const { return x * cw_; }
    double x_hi(std::uint32_t x) const { return x + 1 == nx_ ? lx_ : (x + 1) * cw_; }
    double y_lo(std::uint32_t y) const { return y0_ + y * ch_; }
    double y_hi(std::uint32_t y) const { return y + 1 == ny_ ? y0_ + ly_ : y0_ + (y + 1) * ch_; }

    void clear() { lists_.clear(); }
    // The cells' lists (checkpoints); load() after build() with the same geometry and n.
    void save_lists(ByteWriter& out) const { lists_.save(out); }
    void load_lists(ByteReader& in) {
        lists_.load(in);
    }  // empties every cell (before a re-insertion of all particles)
    void insert(std::uint32_t id, std::uint32_t cell) {
        VG_ASSERT(cell < nx_ * ny_, "insert: the cell exists");
        lists_.push_front(id, cell);
    }
    // Takes id out of `cell`, the cell whose list holds it.
    void remove(std::uint32_t id, [[maybe_unused]] std::uint32_t cell) {
        VG_ASSERT(contains(cell, id), "remove: a disk is in the list of the cell it is recorded in");
        lists_.remove(id);
    }
    // Whether id is in cell's list (walks the list: for checks and tests, not the event loop).
    bool contains(std::uint32_t cell, std::uint32_t id) const {
        for (std::uint32_t j = head(cell); j != end(); j = next(j))
            if (j == id) return true;
        return false;
    }
    std::uint32_t end() const { return lists_.end(); }  // head() and next() past a cell's last disk
    std::uint32_t head(std::uint32_t cell) const { return lists_.head(cell); }
    std::uint32_t next(std::uint32_t id) const { return lists_.next(id); }
    const std::uint32_t* next_data() const { return lists_.next_data(); }
    // Asks the cache for the list heads of the three rows around `cell` (wrap-around rows are
    // left out: a prefetch is only a hint).
    void prefetch_heads(std::uint32_t cell) const {
        const std::uint32_t* h = lists_.head_data();
        __builtin_prefetch(h + cell);
        if (cell >= nx_) __builtin_prefetch(h + (cell - nx_));
        if (cell + nx_ < nx_ * ny_) __builtin_prefetch(h + (cell + nx_));
    }

    // The up-to-9 distinct cells around `cell` (itself included); returns how many. With `shift`,
    // also the periodic offset to add to a position in each of them to get its image next to `cell`.
    int neighbourhood(std::uint32_t cell, std::uint32_t out[9]) const;
    int neighbourhood(std::uint32_t cell, std::uint32_t out[9], CellOffset shift[9]) const;
    // The same for the cell at column x, row y (the event loop has them at hand: no division).
    int neighbourhood(std::uint32_t x, std::uint32_t y, std::uint32_t out[9], CellOffset shift[9]) const;
    // The cells (with their offsets) that a particle just arrived in cell (x, y) has newly in reach:
    // the far column (dx = +1 or -1, dy = 0) or far row (dx = 0, dy = +1 or -1) of its 3x3
    // neighbourhood, as seen from `cell`. Up to 3; none beyond a wall. Taken per periodic image,
    // this is exact for any grid size: the neighbourhood moved by one column or row.
    int entering(std::uint32_t x, std::uint32_t y, int dx, int dy, std::uint32_t out[3],
                 CellOffset shift[3]) const;

  private:
    // The 3 columns and up-to-3 rows of the neighbourhood of (x, y), with their periodic offsets;
    // row_ok[k] is false for a row beyond a wall.
    struct Axes {
        std::uint32_t xs[3], ys[3];
        double sx[3], sy[3];
        bool row_ok[3];
    };
    Axes axes(std::uint32_t x, std::uint32_t y) const;
    // No neighbour wraps around or lies beyond a wall: neighbours are plain index offsets.
    bool interior(std::uint32_t x, std::uint32_t y) const {
        return x > 0 && x + 1 < nx_ && y > 0 && y + 1 < ny_;
    }

    double lx_ = 0, ly_ = 0, y0_ = 0, cw_ = 0, ch_ = 0;  // ly_: extent of the grid in y
    bool periodic_y_ = false;
    std::uint32_t nx_ = 0, ny_ = 0;
    IntrusiveLists lists_;
};

}  // namespace vg
