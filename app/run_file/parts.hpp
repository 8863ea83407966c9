#pragma once
// The pieces a run file is put together from (internal to app/run_file/): the names of its
// string values (one table per enum, engine/enum_names.hpp), its built-in defaults, the readers of its
// tables, the --set overrides and the checks that need more than one table. app/run_file/run_file.cpp (build)
// calls them in that order.

#include <cstddef>
#include <string>

#include <toml++/toml.h>

#include "app/run_file/run_file.hpp"
#include "app/run_file/toml_reader.hpp"
#include "engine/wall_kind_names.hpp"

namespace vg::app::reading {

inline constexpr Choice<Placement> kPlacements[] = {
    {"random", Placement::Random}, {"lattice", Placement::Lattice}, {"given", Placement::Given}};
inline constexpr Choice<VelocityStart> kVelocityStarts[] = {{"gaussian", VelocityStart::Gaussian},
                                                            {"fixed_speed", VelocityStart::FixedSpeed}};
inline constexpr Choice<Driving> kDrivings[] = {{"none", Driving::None},
                                                {"white_noise", Driving::WhiteNoise}};
inline constexpr Choice<NoiseConvention> kConventions[] = {
    {"equal_velocity_kicks", NoiseConvention::EqualVelocityKicks},
    {"equal_force", NoiseConvention::EqualForce}};
inline constexpr Choice<ProgressMode> kProgressModes[] = {{"auto", ProgressMode::Auto},
                                                          {"bar", ProgressMode::Bar},
                                                          {"lines", ProgressMode::Lines},
                                                          {"none", ProgressMode::None}};
inline constexpr Choice<TrajectoryPrecision> kTrajectoryPrecisions[] = {
    {"single", TrajectoryPrecision::Single}, {"double", TrajectoryPrecision::Double}};

// The run-file key of species i (0-based, as in --set species[1].mass=3): "species[1]".
inline std::string species_key(std::size_t i) {
    return "species[" + std::to_string(i) + "]";
}

inline const char* to_string(WallKind kind) {
    return name_of(kWallKindNames, kind);
}

// Built-in values that differ from the definition structs' zero-means-derive defaults; they are those
// of assets/presets/default.toml (the paper's default gas), which presets_test compares key by key.
inline constexpr double kDefaultAlpha = 0.9;   // restitution.alpha: the paper's section III gas
inline constexpr std::size_t kDefaultN = 500;  // particles.n: the paper's N
inline constexpr double kDefaultAverageTime =
    40000.0;  // average.time when neither time nor collisions is given

// [box], [particles], [[species]], [restitution], [walls], gravity, [initial], [driving], [engine]
// (app/run_file/world.cpp).
void read_world(const TableReader& root, WorldDef& w);

// [steady], [average], [observables], [output] (app/run_file/control.cpp).
void read_run_control(const TableReader& root, RunFile& run);

// Applies "key=value" (spaces around key and value ignored); `flag_label` names it in messages (the
// flag that stands for it; empty = "--set key") (app/run_file/overrides.cpp).
void apply_override(toml::table& root, const std::string& assignment, const std::string& flag_label);

// Engine parameter names (DefinitionError::parameter) -> run-file keys (app/run_file/checks.cpp).
std::string run_file_key(const std::string& parameter);

// --n: the run file's composition scaled to n disks (app/run_file/checks.cpp).
void scale_composition(const std::string& label, WorldDef& w, std::size_t n);

// Refuses a world with a source of energy and no sink (app/run_file/checks.cpp).
void require_steady_state(const Context& ctx, const toml::table& table, const WorldDef& w);

}  // namespace vg::app::reading
