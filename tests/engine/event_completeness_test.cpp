// Completeness of the event calendar: the next velocity-changing event the engine resolves is the
// earliest contact (pair or wall) a brute-force test of all N(N-1)/2 pairs finds from the same
// state. This is the property the cell list, the one-event-per-particle calendar with lazy
// invalidation and the partial rescans after cell crossings must keep (dynamics.hpp): a missed
// contact lets disks pass through each other, a spurious one makes them bounce off nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "engine/kernels/free_flight.hpp"
#include "engine/kernels/pair_time.hpp"
#include "engine/kernels/sinusoidal_wall.hpp"
#include "engine/never.hpp"
#include "engine/world.hpp"
#include "tests/support/random_worlds.hpp"
#include "tests/support/test_worlds.hpp"

namespace {

struct FirstContact : vg::EventObserver {
    bool seen = false;
    double time = 0.0;
    void on_collision(const vg::CollisionRecord& r) override { note(r.time); }
    void on_wall(const vg::WallRecord& r) override { note(r.time); }
    void note(double t) {
        if (!seen) time = t;
        seen = true;
    }
};

// The earliest future contact, and the grazing ones before it. A pair that passes at a distance
// within rounding of sigma (disc <= 1e-10 b^2 in pair_time.hpp's terms) may meet or not depending
// on the last bit of a position, and the engine computes positions from each disk's own last event:
// such a contact may happen or not, at its tangent time.
struct Forecast {
    double sure = vg::kNever;     // time ahead of the snapshot
    std::vector<double> grazing;  // times ahead
    void add_pair(vg::Vec2 dr, vg::Vec2 dv, double sigma) {
        const double b = dot(dr, dv);
        if (b >= 0.0) return;  // receding
        const double c = norm2(dr) - sigma * sigma;
        if (c > 0.0 && std::abs(b * b - norm2(dv) * c) <= 1e-10 * b * b)
            grazing.push_back(c / -b);
        else
            sure = std::min(sure, vg::pair_collision_time(dr, dv, sigma));
    }
};

// Forecast from a snapshot, by testing every pair and every disk against the walls of the resolved
// definition d (fixed walls at y = 0 and y = ly; sinusoidal ones by the kernel's root search, up to
// the earliest other contact). Pairs are tested at their minimum image, and with all_images also at
// every other periodic image within reach before the earliest contact found
// (|dr + shift| <= sigma + |dv| t): in a box a few diameters wide a pair can meet through an image
// several box lengths away from the nearest one.
Forecast brute_force_next_contact(const vg::Snapshot& s, const vg::WorldDef& d, bool all_images) {
    const bool periodic_y = s.bottom == vg::WallKind::Periodic;
    const double g = d.gravity;
    Forecast f;
    const std::size_t n = s.size();
    auto radius = [&](std::size_t i) { return 0.5 * s.species[s.species_of[i]].diameter; };
    auto nearest = [&](std::size_t i, std::size_t j) {
        vg::Vec2 dr = s.position[i] - s.position[j];
        dr.x = vg::min_image(dr.x, s.lx);
        if (periodic_y) dr.y = vg::min_image(dr.y, s.ly);
        return dr;
    };
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j)
            f.add_pair(nearest(i, j), s.velocity[i] - s.velocity[j], radius(i) + radius(j));
        if (periodic_y) continue;
        const vg::Vec2 r = s.position[i], v = s.velocity[i];
        if (d.bottom.kind != vg::WallKind::Sinusoidal)
            f.sure = std::min(f.sure, vg::time_to_fall(r.y - radius(i), v.y, g));
        if (d.top.kind != vg::WallKind::Sinusoidal)
            f.sure = std::min(f.sure, vg::time_to_rise(s.ly - radius(i) - r.y, v.y, g));
    }
    for (int side = 0; side < 2 && !periodic_y; ++side) {
        const vg::WallDef& wd = side == 0 ? d.bottom : d.top;
        if (wd.kind != vg::WallKind::Sinusoidal) continue;
        const vg::SinusoidalWall wall{side == 0 ? 0.0 : s.ly, wd.amplitude, wd.frequency, wd.phase};
        for (std::size_t i = 0; i < n; ++i) {
            // Up to the earliest other contact; with none, far enough that a slow disk drifting
            // towards the wall (no gravity) has entered its sweep and met it: one more period.
            double ahead = 64.0 / wd.frequency;
            const double vy = side == 0 ? -s.velocity[i].y : s.velocity[i].y;  // towards the wall
            if (g == 0.0 && vy > 0.0) {
                const double gap = side == 0 ? s.position[i].y - radius(i) - wall.rest - wall.amplitude
                                             : wall.rest - wall.amplitude - s.position[i].y - radius(i);
                ahead = std::max(ahead, std::max(gap, 0.0) / vy + 2.0 / wd.frequency);
            }
            const double limit = s.time + (f.sure < vg::kNever ? f.sure : ahead);
            const double t = vg::sinusoidal_wall_time(s.time, s.position[i].y, s.velocity[i].y, g, radius(i),
                                                      wall, side == 0 ? 1.0 : -1.0, limit);
            if (t < vg::kNever) f.sure = std::min(f.sure, t - s.time);
        }
    }
    // Two passes: the first reaches as far as the earliest contact found so far (16 box lengths if
    // none), the second as far as the earliest one the first found, so that every image that can
    // be met before the answer is tested (in a dilute gas in a small box a pair can meet through
    // an image 20 box lengths away).
    for (int pass = 0; all_images && pass < 2; ++pass)
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j) {
                const vg::Vec2 dr = nearest(i, j), dv = s.velocity[i] - s.velocity[j];
                const double sigma = radius(i) + radius(j);
                const double reach =
                    sigma + (f.sure < vg::kNever ? norm(dv) * f.sure : 16.0 * std::max(s.lx, s.ly));
                const int kx = static_cast<int>(std::ceil(reach / s.lx));
                const int ky = periodic_y ? static_cast<int>(std::ceil(reach / s.ly)) : 0;
                for (int ix = -kx; ix <= kx; ++ix)
                    for (int iy = -ky; iy <= ky; ++iy)
                        if (ix != 0 || iy != 0) f.add_pair(dr + vg::Vec2{ix * s.lx, iy * s.ly}, dv, sigma);
            }
    return f;
}

struct Window {
    int contacts = 4000;          // forecasts made
    std::uint64_t warmup = 2000;  // collisions before the first one (leave the start behind)
    bool all_images = false;      // see brute_force_next_contact
    bool may_run_dry = false;     // a forecast of no contact at all ends the window (a cooled gas)
};

struct WindowResult {
    int met = 0;               // forecasts met by a contact at the forecast time (grazing ones apart)
    std::uint64_t kicks = 0;   // forecasts ended by a driving kick instead
    std::uint64_t events = 0;  // events processed in the window
};

// Steps the World event by event; before each contact, compares it with the brute-force forecast.
// The clock must never pass the forecast without a contact. A white-noise kick changes a velocity
// without a record: it ends the wait (the forecast is void), if it comes no later than the forecast.
WindowResult expect_every_contact_on_time(const vg::WorldDef& def, const std::string& label,
                                          Window win = {}) {
    WindowResult out;
    vg::World w(def);
    const vg::WorldDef& d = w.definition();
    // advance_collisions, but bounded: an engine that loses its collisions fails below instead.
    for (std::uint64_t e = 0; e < 1000 * win.warmup && w.counters().collisions < win.warmup; ++e)
        w.advance_events(1);
    FirstContact seen;
    w.add_observer(&seen);
    const std::uint64_t events0 = w.counters().events;
    const bool driven = d.driving.kind != vg::Driving::None;
    for (int k = 0; k < win.contacts; ++k) {
        const vg::Snapshot s = w.snapshot();
        const Forecast f = brute_force_next_contact(s, d, win.all_images);
        const double forecast = s.time + f.sure;
        if (win.may_run_dry && !driven && !std::isfinite(forecast)) break;
        // Only a kick can make disks that never meet approach again.
        EXPECT_TRUE(driven || std::isfinite(forecast))
            << label << ": nothing left to happen at t = " << s.time;
        if (::testing::Test::HasFailure()) return out;
        const double tol = 1e-9 * std::max(1.0, std::isfinite(forecast) ? std::abs(forecast) : 0.0);
        const std::uint64_t kicks = w.counters().kicks;
        seen.seen = false;
        while (!seen.seen && w.counters().kicks == kicks) {
            EXPECT_EQ(w.advance_events(1), 1u) << label;
            EXPECT_LE(w.time(), forecast + tol)
                << label << ": clock passed contact " << k << " due, t = " << s.time;
            if (::testing::Test::HasFailure()) return out;
        }
        if (!seen.seen) {
            ++out.kicks;
            continue;
        }
        const bool grazed = std::any_of(f.grazing.begin(), f.grazing.end(), [&](double dt) {
            return dt < f.sure && std::abs(seen.time - (s.time + dt)) <= 1e-4 * dt + tol;
        });
        if (grazed) continue;
        EXPECT_TRUE(std::isfinite(forecast))
            << label << ": contact " << k << " where none was due, t = " << s.time;
        EXPECT_NEAR(seen.time, forecast, tol) << label << ": contact " << k << " at t = " << s.time;
        if (::testing::Test::HasFailure()) return out;
        ++out.met;
    }
    out.events = w.counters().events - events0;
    EXPECT_NO_THROW(w.validate()) << label;
    return out;
}

vg::WorldDef paper_box(std::size_t n, double eta0, double alpha, std::uint64_t seed) {
    vg::WorldDef d;
    d.species[0].count = n;
    d.eta0 = eta0;
    d.alpha_all = alpha;
    d.seed = seed;
    return d;  // sawtooth walls, v0 = 1
}

// Two species: n1 unit disks and n2 disks of the given diameter and mass.
void make_bidisperse(vg::WorldDef& d, std::size_t n1, std::size_t n2, double diameter, double mass) {
    d.species = {vg::SpeciesDef{}, vg::SpeciesDef{}};
    d.species[0].count = n1;
    d.species[1].count = n2;
    d.species[1].diameter = diameter;
    d.species[1].mass = mass;
}

// A sinusoidal wall y_w = rest + amplitude sin(2 pi frequency t + phase).
vg::WallDef sine_wall(double amplitude, double frequency, double phase = 0.0) {
    vg::WallDef w;
    w.kind = vg::WallKind::Sinusoidal;
    w.amplitude = amplitude;
    w.frequency = frequency;
    w.phase = phase;
    return w;
}

// Disks of diameter 1.4 in a box exactly 3 diameters wide: 3 * 1.4 / 1.4 rounds to
// 2.9999999999999996, so the cell list has 2 columns, and a neighbourhood holds the other column
// twice, at two periodic offsets.
constexpr double kWide = 1.4;

vg::WorldDef two_column_gas(std::size_t n, double ly, bool periodic_y, std::uint64_t seed) {
    auto d = vg::testing::periodic_gas(n, 0.1, 1.0, seed);
    d.species[0].diameter = kWide;
    d.lx = 3.0 * kWide;
    d.ly = ly;
    if (!periodic_y) d.bottom.kind = d.top.kind = vg::WallKind::Elastic;
    return d;
}

}  // namespace

TEST(EventCompleteness, DiluteElasticPeriodicGas) {
    expect_every_contact_on_time(vg::testing::periodic_gas(150, 0.05, 1.0, 3), "periodic eta 0.05");
}

TEST(EventCompleteness, DensePeriodicGasOnASmallGrid) {
    // 3 x 3 cells: the neighbourhood wraps onto itself, each column holds several images.
    auto d = vg::testing::periodic_gas(16, 0.35, 1.0, 5);
    d.engine.cell_occupancy = 2.0;
    expect_every_contact_on_time(d, "small periodic grid");
}

TEST(EventCompleteness, InelasticGasBetweenSawtoothWalls) {
    expect_every_contact_on_time(paper_box(150, 0.04, 0.9, 7), "vibrated alpha 0.9");
}

TEST(EventCompleteness, RoughBidisperseMixtureBetweenSawtoothWalls) {
    auto d = paper_box(0, 0.08, 0.8, 9);
    make_bidisperse(d, 80, 40, 2.0, 4.0);
    d.alpha_t_all = 0.4;
    expect_every_contact_on_time(d, "rough mixture");
}

TEST(EventCompleteness, GasUnderGravityOnAVibratingFloor) {
    auto d = paper_box(120, 0.05, 0.95, 11);
    d.gravity = 0.05;
    d.top.kind = vg::WallKind::Elastic;
    expect_every_contact_on_time(d, "gravity");
}

TEST(EventCompleteness, LargeCellsWithManyDisksEach) {
    auto d = vg::testing::periodic_gas(150, 0.1, 0.9, 13);
    d.engine.cell_occupancy = 3.0;
    expect_every_contact_on_time(d, "occupancy 3");
}

TEST(EventCompleteness, ThermalWallsRedrawingVelocities) {
    // Random outgoing velocities (the tangential one redrawn at the bottom), two temperatures.
    auto d = paper_box(60, 0.1, 0.9, 15);
    d.bottom.kind = d.top.kind = vg::WallKind::Thermal;
    d.bottom.temperature = 2.0;
    d.bottom.redraw_tangential = true;
    d.top.temperature = 0.5;
    const WindowResult r = expect_every_contact_on_time(d, "thermal walls", {.contacts = 3000});
    EXPECT_EQ(r.met, 3000);
}

TEST(EventCompleteness, WhiteNoiseDrivenPeriodicGas) {
    // Kicks change velocities between contacts (no record); every N kicks the drift is removed,
    // which changes every velocity at once.
    auto d = vg::testing::periodic_gas(60, 0.15, 0.8, 17);
    d.driving.kind = vg::Driving::WhiteNoise;
    d.driving.kick_rate = 0.5;
    const WindowResult r = expect_every_contact_on_time(d, "white noise", {.contacts = 4000});
    EXPECT_GT(r.kicks, 1000u);
    EXPECT_GT(r.met, 2000);
}

TEST(EventCompleteness, DrivenRoughMixtureWithEqualForceKicks) {
    auto d = vg::testing::periodic_gas(0, 0.2, 0.7, 19);
    make_bidisperse(d, 30, 15, 1.6, 2.5);
    d.alpha_t_all = 0.2;
    d.driving.kind = vg::Driving::WhiteNoise;
    d.driving.kick_rate = 0.5;
    d.driving.convention = vg::NoiseConvention::EqualForce;
    const WindowResult r = expect_every_contact_on_time(d, "driven mixture", {.contacts = 3000});
    EXPECT_GT(r.kicks, 1000u);
    EXPECT_GT(r.met, 1000);
}

TEST(EventCompleteness, TallPeriodicBoxTwoCellsWide) {
    auto d = two_column_gas(14, 40.0, true, 21);
    ASSERT_EQ(std::floor(d.lx / kWide), 2.0);  // two columns (see kWide)
    const WindowResult r =
        expect_every_contact_on_time(d, "2 columns", {.contacts = 4000, .all_images = true});
    EXPECT_EQ(r.met, 4000);
}

TEST(EventCompleteness, PeriodicGridOfTwoByTwoCells) {
    // Three disks in a box 3 diameters square: every cell is in every neighbourhood, twice over.
    auto d = two_column_gas(3, 3.0 * kWide, true, 23);
    ASSERT_EQ(std::floor(d.ly / kWide), 2.0);
    expect_every_contact_on_time(d, "2 x 2 cells", {.contacts = 4000, .all_images = true});
}

TEST(EventCompleteness, DrivenGasOnATwoByTwoGridRemovingDriftEveryThreeKicks) {
    auto d = two_column_gas(3, 3.0 * kWide, true, 25);
    d.alpha_all = 0.8;
    d.driving.kind = vg::Driving::WhiteNoise;
    d.driving.kick_rate = 1.0;
    const WindowResult r =
        expect_every_contact_on_time(d, "driven 2 x 2 cells", {.contacts = 4000, .all_images = true});
    EXPECT_GT(r.kicks, 1500u);
    EXPECT_GT(r.met, 1200);
}

TEST(EventCompleteness, TallPeriodicBoxThreeCellsWide) {
    auto d = vg::testing::periodic_gas(30, 0.1, 1.0, 27);
    d.lx = 3.0;
    d.ly = 20.0;
    expect_every_contact_on_time(d, "3 columns", {.contacts = 4000, .all_images = true});
}

TEST(EventCompleteness, OneRowOfCellsBetweenSawtoothAndThermalWalls) {
    // ny = 1: the only row is next to both walls; crossings are all along x.
    auto d = paper_box(15, 0.0, 0.9, 29);
    d.lx = 40.0;
    d.ly = 1.9;
    d.top.kind = vg::WallKind::Thermal;
    expect_every_contact_on_time(d, "one row", {.contacts = 4000});
}

TEST(EventCompleteness, TwoByTwoCellsBetweenWalls) {
    auto d = two_column_gas(3, 3.0, false, 31);
    d.alpha_all = 0.9;
    d.bottom.kind = vg::WallKind::Thermal;
    expect_every_contact_on_time(d, "2 x 2 cells, walls", {.contacts = 4000, .all_images = true});
}

TEST(EventCompleteness, SinusoidalFloorUnderGravityAndFastCeilingWithRechecks) {
    // The fast ceiling (16 periods = 3.2 time units of search) makes slow disks re-check later.
    auto d = paper_box(50, 0.06, 0.9, 33);
    d.gravity = 0.2;
    d.bottom = sine_wall(0.5, 0.5);
    d.top = sine_wall(0.05, 5.0, 1.0);
    expect_every_contact_on_time(d, "sinusoidal walls", {.contacts = 3000});
}

TEST(EventCompleteness, NarrowBoxBetweenSinusoidalWalls) {
    // Three columns; the floor's reach (0.7) puts its contacts in the first two rows.
    auto d = paper_box(6, 0.0, 0.9, 35);
    d.lx = 3.0;
    d.ly = 8.0;
    d.gravity = 0.3;
    d.bottom = sine_wall(0.7, 1.0);
    d.top = sine_wall(0.2, 0.03);
    expect_every_contact_on_time(d, "narrow sinusoidal", {.contacts = 4000, .all_images = true});
}

TEST(EventCompleteness, SlotsReSortedDuringTheWindow) {
    // Slots are re-sorted in cell order every 20 * max(N, 64) = 1280 events here: partners in the
    // calendar and in the kept candidates must follow their disks.
    auto d = vg::testing::periodic_gas(20, 0.25, 1.0, 37);
    const WindowResult r = expect_every_contact_on_time(d, "re-sorted", {.contacts = 4000});
    EXPECT_GT(r.events, 5u * 1280u);
}

TEST(EventCompleteness, SlotsSortedBeforeAnyDiskHasCollided) {
    // The World sorts its slots once at construction, when every collision counter is still 0: a
    // candidate left naming its partner's old slot would pass the counter check of a crossing.
    expect_every_contact_on_time(vg::testing::periodic_gas(100, 0.02, 1.0, 43), "sorted at the start",
                                 {.contacts = 300, .warmup = 0});
}

// N disks of diameter 1.25 at given positions and velocities in a periodic 16 x 16 box cut into
// 8 x 8 cells of side 2. Positions on a quarter-unit lattice and speeds of 0 or 1 along the axes
// make contacts and crossings fall on exactly the same (dyadic) times.
vg::WorldDef lattice_gas(const vg::GivenState& given) {
    vg::WorldDef d = vg::testing::periodic_gas(given.position.size(), 0.0, 1.0, 1);
    d.species[0].diameter = 1.25;
    d.lx = d.ly = 16.0;
    d.engine.cell_occupancy = 0.55;  // a target side of 1.88 at N = 40: 8 cells along each axis
    d.initial.placement = vg::Placement::Given;
    d.initial.given = given;
    return d;
}

TEST(EventCompleteness, SimultaneousContactsAndCrossingsInRows) {
    // Eight rows, 1.5 to 2.5 apart, of disks moving along x at -1, 0 or +1: every collision is
    // head-on and only swaps velocities, so the dynamics stays exact for good; contacts coincide
    // with cell crossings and with other contacts (chains of touching disks at one instant), and
    // the rows at y = 0, 2, 4, ... run exactly along the edges of their cells.
    std::mt19937 gen(41);
    vg::GivenState given;
    for (const double y : {0.0, 2.0, 4.0, 5.5, 8.0, 10.0, 12.0, 13.5})
        for (int placed = 0; placed < 5;) {
            const double x = 0.25 * static_cast<double>(gen() % 64);
            bool free = true;
            for (std::size_t k = 0; k < given.position.size(); ++k)
                free = free && (given.position[k].y != y ||
                                std::abs(vg::min_image(x - given.position[k].x, 16.0)) >= 1.25);
            if (!free) continue;
            given.position.push_back({x, y});
            given.velocity.push_back({static_cast<double>(gen() % 3) - 1.0, 0.0});
            ++placed;
        }
    expect_every_contact_on_time(lattice_gas(given), "rows",
                                 {.contacts = 3000, .warmup = 0, .all_images = true});
}

TEST(EventCompleteness, SimultaneousContactsAndCrossingsOnALattice) {
    // The same lattice in 2D, speeds along both axes: exact ties at first, until oblique
    // collisions spread the velocities.
    std::mt19937 gen(39);
    const vg::Vec2 dirs[4] = {{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}};
    vg::GivenState given;
    while (given.position.size() < 40) {
        const vg::Vec2 r{0.25 * static_cast<double>(gen() % 64), 0.25 * static_cast<double>(gen() % 64)};
        bool free = true;
        for (const vg::Vec2& q : given.position)
            free = free && std::pow(vg::min_image(r.x - q.x, 16.0), 2) +
                                   std::pow(vg::min_image(r.y - q.y, 16.0), 2) >=
                               1.25 * 1.25;
        if (!free) continue;
        given.position.push_back(r);
        given.velocity.push_back(dirs[gen() % 4]);
    }
    expect_every_contact_on_time(lattice_gas(given), "lattice",
                                 {.contacts = 2000, .warmup = 0, .all_images = true});
}

TEST(EventCompleteness, RandomDefinitions) {
    // Definitions drawn at random (random_worlds.hpp: species, walls of every kind, gravity,
    // driving, cell occupancy, box shapes down to a few diameters), each checked contact by contact
    // against the all-pairs forecast with every periodic image. Those that cannot be built, or end
    // in an inelastic collapse, are skipped; enough must run. VIBROGAS_RANDOM_WORLDS=K runs K of
    // them (a longer campaign) instead of the default 24.
    const char* env = std::getenv("VIBROGAS_RANDOM_WORLDS");
    const int want = env ? std::atoi(env) : 24;
    vg::testing::RandomRange range;
    range.max_species = 2;
    range.max_count = 40;
    range.min_alpha = 0.7;
    range.impossible_values = false;
    int checked = 0, skipped = 0, contacts = 0;
    for (std::uint64_t seed = 5000; checked < want && seed < 5000 + 20 * static_cast<std::uint64_t>(want);
         ++seed) {
        vg::WorldDef def = vg::testing::random_definition(seed, range);
        def.engine.validate_every = 0;  // the forecast is the stricter check here
        // Nothing feeds energy in: make the gas conservative. A freely cooling one reaches times
        // of 10^20 and more within the window (collision times grow like the time itself), where
        // a double has no digits left for the time between two events.
        auto feeds = [](const vg::WallDef& w) {
            return w.kind != vg::WallKind::Periodic && w.kind != vg::WallKind::Elastic;
        };
        if (def.driving.kind == vg::Driving::None && !feeds(def.bottom) && !feeds(def.top)) {
            def.alpha_all = 1.0;
            def.alpha_t_all = -1.0;
        }
        try {
            if (vg::check(def)) {
                ++skipped;
                continue;
            }
            vg::World probe(def);  // an unplaceable start throws here
        } catch (const std::invalid_argument&) {
            ++skipped;
            continue;
        }
        try {
            const WindowResult r = expect_every_contact_on_time(
                def, "random definition " + std::to_string(seed),
                {.contacts = 400, .warmup = 200, .all_images = true, .may_run_dry = true});
            if (::testing::Test::HasFailure()) return;
            contacts += r.met;
            ++checked;
        } catch (const vg::EngineError& e) {
            EXPECT_NE(std::string(e.what()).find("inelastic collapse"), std::string::npos)
                << "random definition " << seed << ": " << e.what();
            ++skipped;
        }
    }
    std::printf("random definitions: %d checked (%d contacts met), %d skipped\n", checked, contacts, skipped);
    EXPECT_EQ(checked, want);
}
