#pragma once
// WorldDef: everything needed to build a World, as plain values with defaults (zero/empty means
// "derive it"). check() validates it once; the World constructor refuses an invalid one. Parsing of
// run files lives in app/, never here.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/vec2.hpp"

namespace vg {

struct SpeciesDef {
    std::string name;             // label for outputs ("1", "big", ...); empty = index + 1
    double mass = 1.0;            // in units of the reference mass
    double diameter = 1.0;        // in units of the reference diameter
    std::size_t count = 0;        // number of particles; 0 = use fraction * WorldDef::n_total
    double fraction = 0.0;        // number fraction, used only when count == 0
    double inertia_factor = 0.5;  // q in I = q m sigma^2 / 4, in [1e-12, 1] (paper App. A; 1/2 uniform)
};

enum class WallKind {
    Periodic,    // no wall: y is periodic (both ends must then be Periodic)
    Elastic,     // specular reflection, v_y' = -v_y
    Sawtooth,    // vibrating wall of paper III.A(2): fixed position, v_y' = +-2 v0 - v_y
    Thermal,     // thermal wall of paper III.A(1), outgoing normal speed from the flux Maxwellian
    Sinusoidal,  // finite-amplitude vibrating wall y_w(t) = rest + A sin(2 pi f t + phase), elastic
};

struct WallDef {
    WallKind kind = WallKind::Sawtooth;
    double velocity = 1.0;           // v0 of a sawtooth wall (> 0; the sign is set by the side)
    double temperature = 1.0;        // T0 of a thermal wall
    bool redraw_tangential = false;  // thermal wall: also draw v_x from the Gaussian at T0
    double amplitude = 0.0;          // sinusoidal wall: A (> 0)
    double frequency = 0.0;          // sinusoidal wall: f (> 0); peak wall speed 2 pi f A
    double phase = 0.0;              // sinusoidal wall: phase at t = 0, radians
};

// How far a wall can reach into the box from its rest position (A for a sinusoidal wall).
inline double wall_reach(const WallDef& w) {
    return w.kind == WallKind::Sinusoidal ? w.amplitude : 0.0;
}

enum class Placement {
    Random,   // random sequential insertion; fails with a clear error near its packing limit
    Lattice,  // square lattice filling the box, then melted by the dynamics
    Given,    // positions (and velocities, spins) listed in InitialDef::given
};

// An explicit start: one entry per particle, in species order (all of species 0 first, ...).
struct GivenState {
    std::vector<Vec2> position;
    std::vector<Vec2> velocity;  // empty = Gaussian at the initial temperature
    std::vector<double> omega;   // empty = zero (smooth) or Gaussian (rough)
};

enum class VelocityStart {
    Gaussian,    // Maxwellian at the initial temperature
    FixedSpeed,  // one speed, random directions (far from equilibrium: for relaxation tests)
};

struct InitialDef {
    double temperature = 1.0;  // kinetic temperature of the start, zero total momentum
    Placement placement = Placement::Random;
    VelocityStart velocities = VelocityStart::Gaussian;
    GivenState given;  // used with Placement::Given
};

// Homogeneous driving ("stochastic thermostat", paper IV.C and its refs. [17], [25]): white-noise
// accelerations realised as Gaussian velocity kicks given to one disk at a time, at Poisson times.
enum class Driving { None, WhiteNoise };

enum class NoiseConvention {
    // Same velocity-kick variance for every species: dv = xi dW with one xi for all, i.e. a random
    // force proportional to the mass (van Noije & Ernst's stochastic thermostat). The default,
    // because it is the thermostat of the homogeneously heated mixtures the paper compares with.
    EqualVelocityKicks,
    // Same force variance for every species: velocity kicks scale as 1/m.
    EqualForce,
};

struct DrivingDef {
    Driving kind = Driving::None;
    // xi0^2: velocity variance added per unit time per component to a disk of unit mass (for
    // EqualVelocityKicks, to every disk). Energy injection per disk of mass m: m xi0^2 (2D).
    double strength = 1.0;
    NoiseConvention convention = NoiseConvention::EqualVelocityKicks;
    // Kicks per disk per unit time; white noise is the limit of a large rate at fixed strength.
    double kick_rate = 1.0;
    // Kicks change the total momentum; every N kicks the centre-of-mass velocity is removed.
    bool remove_drift = true;
};

struct EngineOptions {
    std::uint64_t validate_every = 0;  // full overlap/cell check every K events (0 = never)
    double overlap_tolerance = 1e-9;   // relative overlap a validation accepts (rounding)
    double cell_occupancy = 0.5;       // target mean number of particles per cell (cells >= sigma_max)
    // Inelastic collapse guard: a disk colliding `collapse_streak` times in a row, each within
    // `collapse_dt` of its previous collision, stops the run with EngineError.
    double collapse_dt = 1e-9;
    std::uint32_t collapse_streak = 5000;
    // TC model (Luding & McNamara, Granular Matter 1, 113 (1998)): a collision within tc of either
    // disk's previous collision is elastic in the normal direction. 0 = off (the default).
    double tc = 0.0;
};

struct WorldDef {
    std::vector<SpeciesDef> species{SpeciesDef{}};
    std::size_t n_total = 0;  // used with species fractions
    // Row-major ns x ns restitution matrices; empty = fill from the scalar below.
    std::vector<double> alpha;    // normal restitution alpha_ij in [0, 1]
    std::vector<double> alpha_t;  // tangential restitution in [-1, 1]; -1 = smooth
    double alpha_all = 1.0;       // alpha_ij when the matrix is empty
    double alpha_t_all = -1.0;    // alpha^t_ij when the matrix is empty

    double lx = 0.0;      // box width; 0 = from eta0 and aspect
    double ly = 0.0;      // box height; 0 = from eta0 and aspect
    double eta0 = 0.04;   // mean packing fraction, used when lx, ly are 0
    double aspect = 1.0;  // ly / lx when derived from eta0

    double gravity = 0.0;  // g >= 0 along -y (paper: none); needs walls in y
    WallDef bottom{};      // wall at y = 0
    WallDef top{};         // wall at y = ly
    InitialDef initial{};
    DrivingDef driving{};
    EngineOptions engine{};
    std::uint64_t seed = 1;
};

struct DefinitionError {
    std::string parameter;  // the setting to change, e.g. "alpha", "species[1].mass", "eta0"
    std::string message;    // what is wrong and the allowed range
};

// The smallest inertia factor q (I = q m sigma^2 / 4; q -> 0 puts all the mass at the centre, q = 1
// on the rim). The spin update scales as sigma / (2 I) ~ 1/q and spins as 1/sqrt(q); below about
// 1e-150 spins overflow the w^4 moments. 1e-12 is far below any physical disk and keeps every output
// finite.
inline constexpr double kSmallestInertiaFactor = 1e-12;

// Returns the first problem found, or nothing when the definition can build a World.
std::optional<DefinitionError> check(const WorldDef& def);

// The number fractions of the species given by fraction (count 0) must add up: to 1, or, beside
// species given by count, to the share of n_total the counts leave ((n_total - counts) / n_total,
// each fraction being of n_total); 1 there reads as shares of what the counts leave. Both readings
// resolve to the same counts; any other sum is refused. Relative tolerance 1e-9.
// Part of check(); apart for callers that rescale the composition before checking it.
std::optional<DefinitionError> check_fractions(const WorldDef& def);

// A copy with every derived value filled in: counts per species, full matrices, lx and ly.
// Precondition: check(def) found nothing.
WorldDef resolve(const WorldDef& def);

// Sum of disk areas over box area for a resolved definition.
double packing_fraction(const WorldDef& resolved);

inline bool is_periodic_y(const WorldDef& def) {
    return def.bottom.kind == WallKind::Periodic;
}

}  // namespace vg
