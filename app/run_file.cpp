#include "app/run_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "app/cli_errors.hpp"

namespace vg::app {
namespace {

// ---------------------------------------------------------------------------------------------
// Locating messages: "file:line: key 'a.b': what is wrong".

// A key set on the command line (it has no source line) and how the user typed it.
struct Origin {
    std::string key;    // dotted key, e.g. "restitution.alpha"
    std::string label;  // "--set restitution.alpha" or the flag, "--alpha 0.8"
};

struct Context {
    std::string file;
    std::vector<Origin> origins;  // in the order applied: the last one has the last word
};

std::string where(const Context& ctx, const toml::node* node, const std::string& key) {
    if (node != nullptr && node->source().begin.line > 0) {
        return ctx.file + ":" + std::to_string(node->source().begin.line) + ": key '" + key + "'";
    }
    for (auto it = ctx.origins.rbegin(); it != ctx.origins.rend(); ++it) {
        const std::string& k = it->key;
        if (key == k || key.starts_with(k + ".") || k.starts_with(key + ".") || k.starts_with(key + "[")) {
            return it->label;
        }
    }
    return ctx.file + ": key '" + key + "'";
}

// Shortest text that reads back as the same double ("0.9", "1e-09").
std::string fmt(double x) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

[[noreturn]] void fail(const Context& ctx, const toml::node* node, const std::string& key,
                       const std::string& what) {
    throw UsageError(where(ctx, node, key) + ": " + what);
}

std::string join(const std::string& prefix, std::string_view key) {
    return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

const char* type_name(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::table: return "a table";
        case toml::node_type::array: return "an array";
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a number";
        case toml::node_type::boolean: return "a boolean";
        default: return "a date/time";
    }
}

// A table being read: remembers which keys were used so that any other key is reported.
class TableReader {
public:
    TableReader(const Context& ctx, const toml::table* table, std::string prefix)
        : ctx_(ctx), table_(table), prefix_(std::move(prefix)) {}

    // Fails on any key not in `allowed`.
    void only(std::initializer_list<std::string_view> allowed) const {
        if (table_ == nullptr) return;
        for (auto&& [k, v] : *table_) {
            bool ok = false;
            for (auto a : allowed) ok = ok || (k.str() == a);
            if (!ok) {
                std::string list;
                for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
                if (k.source().begin.line > 0) {
                    throw UsageError(ctx_.file + ":" + std::to_string(k.source().begin.line) +
                                     ": unknown key '" + join(prefix_, k.str()) + "' (allowed here: " +
                                     list + ")");
                }
                fail(ctx_, &v, join(prefix_, k.str()), "unknown key (allowed here: " + list + ")");
            }
        }
    }

    const toml::node* get(std::string_view key) const {
        return table_ == nullptr ? nullptr : table_->get(key);
    }
    std::string key(std::string_view k) const { return join(prefix_, k); }
    const Context& ctx() const { return ctx_; }

    TableReader sub(std::string_view k) const {
        const toml::node* n = get(k);
        if (n == nullptr) return TableReader(ctx_, nullptr, key(k));
        if (!n->is_table()) fail(ctx_, n, key(k), std::string("expected a table, found ") + type_name(*n));
        return TableReader(ctx_, n->as_table(), key(k));
    }

    void read(std::string_view k, double& out) const {
        const toml::node* n = get(k);
        if (n == nullptr) return;
        out = as_double(*n, key(k));
    }
    // Every number of a run file is finite: TOML's inf and nan would make a time that never passes
    // or a histogram of NaN (an inf averaging time, window or PDF range).
    double as_double(const toml::node& n, const std::string& full) const {
        if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
        if (n.is_floating_point()) {
            const double v = n.as_floating_point()->get();
            if (!std::isfinite(v)) fail(ctx_, &n, full, "expected a finite number, found " + fmt(v));
            return v;
        }
        fail(ctx_, &n, full, std::string("expected a number, found ") + type_name(n));
    }
    void read(std::string_view k, int& out) const {
        std::int64_t v = out;
        read_int(k, v, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
        out = static_cast<int>(v);
    }
    void read(std::string_view k, std::uint64_t& out) const {
        const toml::node* n = get(k);
        if (n == nullptr) return;
        std::int64_t v = 0;
        read_int(k, v, 0, std::numeric_limits<std::int64_t>::max());
        out = static_cast<std::uint64_t>(v);
    }
    void read(std::string_view k, std::size_t& out, int /*tag*/) const {
        const toml::node* n = get(k);
        if (n == nullptr) return;
        std::int64_t v = 0;
        read_int(k, v, 0, std::numeric_limits<std::int64_t>::max());
        out = static_cast<std::size_t>(v);
    }
    void read_int(std::string_view k, std::int64_t& out, std::int64_t lo, std::int64_t hi) const {
        const toml::node* n = get(k);
        if (n == nullptr) return;
        if (!n->is_integer()) fail(ctx_, n, key(k), std::string("expected an integer, found ") + type_name(*n));
        const std::int64_t v = n->as_integer()->get();
        if (v < lo || v > hi) {
            fail(ctx_, n, key(k), "value " + std::to_string(v) + " out of range [" + std::to_string(lo) +
                                      ", " + std::to_string(hi) + "]");
        }
        out = v;
    }
    void read(std::string_view k, bool& out) const {
        const toml::node* n = get(k);
        if (n == nullptr) return;
        if (!n->is_boolean()) fail(ctx_, n, key(k), std::string("expected true or false, found ") + type_name(*n));
        out = n->as_boolean()->get();
    }
    void read(std::string_view k, std::string& out) const {
        const toml::node* n = get(k);
        if (n == nullptr) return;
        if (!n->is_string()) fail(ctx_, n, key(k), std::string("expected a string, found ") + type_name(*n));
        out = n->as_string()->get();
    }
    void read(std::string_view k, std::pair<double, double>& out) const {
        const toml::node* n = get(k);
        if (n == nullptr) return;
        const toml::array* a = n->as_array();
        if (a == nullptr || a->size() != 2) fail(ctx_, n, key(k), "expected an array of two numbers [lo, hi]");
        out = {as_double(*a->get(0), key(k)), as_double(*a->get(1), key(k))};
        if (!(out.first < out.second)) fail(ctx_, n, key(k), "expected lo < hi");
    }
    void read(std::string_view k, std::vector<double>& out) const {
        const toml::node* n = get(k);
        if (n == nullptr) return;
        const toml::array* a = n->as_array();
        if (a == nullptr) fail(ctx_, n, key(k), std::string("expected an array of numbers, found ") + type_name(*n));
        out.clear();
        for (const auto& e : *a) out.push_back(as_double(e, key(k)));
    }

    // Range checks on values already read (report at the key's line).
    void require(bool ok, std::string_view k, const std::string& what) const {
        if (!ok) fail(ctx_, get(k), key(k), what);
    }

private:
    const Context& ctx_;
    const toml::table* table_;
    std::string prefix_;
};

// ---------------------------------------------------------------------------------------------
// The world.

// Named values of a run-file string key. The first name of a value is the one written to the
// manifest and listed in messages; later names of the same value are accepted aliases.
template <class E>
struct Choice {
    std::string_view name;
    E value;
};

constexpr Choice<WallKind> kWallKinds[] = {
    {"periodic", WallKind::Periodic},  {"elastic", WallKind::Elastic}, {"sawtooth", WallKind::Sawtooth},
    {"vibrating", WallKind::Sawtooth}, {"thermal", WallKind::Thermal}, {"sinusoidal", WallKind::Sinusoidal}};
constexpr Choice<Placement> kPlacements[] = {
    {"random", Placement::Random}, {"lattice", Placement::Lattice}, {"given", Placement::Given}};
constexpr Choice<VelocityStart> kVelocityStarts[] = {{"gaussian", VelocityStart::Gaussian},
                                                     {"fixed_speed", VelocityStart::FixedSpeed}};
constexpr Choice<Driving> kDrivings[] = {{"none", Driving::None}, {"white_noise", Driving::WhiteNoise}};
constexpr Choice<NoiseConvention> kConventions[] = {
    {"equal_velocity_kicks", NoiseConvention::EqualVelocityKicks},
    {"equal_force", NoiseConvention::EqualForce}};
constexpr Choice<ProgressMode> kProgressModes[] = {{"auto", ProgressMode::Auto},
                                                   {"bar", ProgressMode::Bar},
                                                   {"lines", ProgressMode::Lines},
                                                   {"none", ProgressMode::None}};

template <class E, std::size_t N>
const char* name_of(const Choice<E> (&choices)[N], E value) {
    for (const auto& c : choices)
        if (c.value == value) return c.name.data();  // string literals: NUL-terminated
    return "?";
}

// Reads string key k into out when present and not empty; any other name fails with
// "unknown <what> '<name>' (<the names>)".
template <class E, std::size_t N>
void read_choice(const TableReader& r, std::string_view k, std::string_view what,
                 const Choice<E> (&choices)[N], E& out) {
    std::string s;
    r.read(k, s);
    if (s.empty()) return;
    for (const auto& c : choices) {
        if (c.name == s) {
            out = c.value;
            return;
        }
    }
    std::string list;
    for (const auto& c : choices) {
        if (c.name != name_of(choices, c.value)) continue;  // an alias
        if (!list.empty()) list += ", ";
        list += c.name;
    }
    fail(r.ctx(), r.get(k), r.key(k), "unknown " + std::string(what) + " '" + s + "' (" + list + ")");
}

void read_wall(const TableReader& r, WallDef& wall) {
    read_choice(r, "kind", "wall kind", kWallKinds, wall.kind);
    r.read("velocity", wall.velocity);
    r.read("temperature", wall.temperature);
    r.read("redraw_tangential", wall.redraw_tangential);
    r.read("amplitude", wall.amplitude);
    r.read("frequency", wall.frequency);
    r.read("phase", wall.phase);
    r.require(std::isfinite(wall.velocity) && wall.velocity > 0.0, "velocity", "must be > 0");
    r.require(std::isfinite(wall.temperature) && wall.temperature > 0.0, "temperature", "must be > 0");
    r.require(std::isfinite(wall.amplitude) && wall.amplitude >= 0.0, "amplitude", "must be >= 0");
    r.require(std::isfinite(wall.frequency) && wall.frequency >= 0.0, "frequency", "must be >= 0");
    r.require(std::isfinite(wall.phase), "phase", "must be finite");
}

// alpha = 0.9 or alpha = [[0.9, 0.8], [0.8, 0.7]] (symmetric, ns x ns).
void read_matrix(const TableReader& r, std::string_view k, double& scalar, std::vector<double>& matrix,
                 double lo, double hi) {
    const toml::node* n = r.get(k);
    if (n == nullptr) return;
    if (n->is_number()) {
        scalar = r.as_double(*n, r.key(k));
        r.require(scalar >= lo && scalar <= hi, k, "must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(scalar));
        matrix.clear();
        return;
    }
    const toml::array* rows = n->as_array();
    if (rows == nullptr) fail(r.ctx(), n, r.key(k), std::string("expected a number or an array of arrays, found ") + type_name(*n));
    const std::size_t ns = rows->size();
    matrix.assign(ns * ns, 0.0);
    for (std::size_t i = 0; i < ns; ++i) {
        const toml::array* row = rows->get(i)->as_array();
        if (row == nullptr || row->size() != ns) fail(r.ctx(), rows->get(i), r.key(k), "expected a square matrix (one row per species)");
        for (std::size_t j = 0; j < ns; ++j) {
            const double v = r.as_double(*row->get(j), r.key(k));
            if (!(v >= lo && v <= hi)) {
                fail(r.ctx(), row->get(j), r.key(k),
                     "entries must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
            }
            matrix[i * ns + j] = v;
        }
    }
    for (std::size_t i = 0; i < ns; ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (matrix[i * ns + j] != matrix[j * ns + i]) fail(r.ctx(), n, r.key(k), "matrix must be symmetric (alpha_ij = alpha_ji)");
}

// Species names are CSV column suffixes (T_<name>, P_<name>) and the keys observables look species up
// by, so two species may not share one, and a name may not break a CSV line or the P_all column.
void check_species_names(const TableReader& root, const std::vector<SpeciesDef>& species) {
    const toml::node* list = root.get("species");
    const toml::array* arr = list != nullptr ? list->as_array() : nullptr;
    auto name_node = [&](std::size_t i) -> const toml::node* {
        if (arr == nullptr || i >= arr->size() || arr->get(i)->as_table() == nullptr) return nullptr;
        return arr->get(i)->as_table()->get("name");
    };
    // Named by the user (in the file or with --set), rather than called by its number.
    auto named = [&](std::size_t i) {
        const toml::node* n = name_node(i);
        return n != nullptr && n->is_string() && !n->as_string()->get().empty();
    };
    auto key = [](std::size_t i) { return "species[" + std::to_string(i) + "].name"; };
    for (std::size_t i = 0; i < species.size(); ++i) {
        const std::string& s = species[i].name;
        auto refuse = [&](const std::string& why) {
            fail(root.ctx(), name_node(i), key(i), "species name '" + s + "' " + why);
        };
        if (s.find_first_not_of(" \t") == std::string::npos)
            refuse("is blank; give a name, or leave name out to call the species " + std::to_string(i + 1));
        if (s.find(',') != std::string::npos) refuse("contains a comma, which would split its CSV columns; rename it");
        if (s.find('"') != std::string::npos) refuse("contains a quote, which would break its CSV columns; rename it");
        if (std::any_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
            refuse("contains a control character (newline, tab), which would break its CSV columns; rename it");
        if (s == "all") refuse("is taken by the columns of all species together (P_all); rename it");
        for (std::size_t j = 0; j < i; ++j) {
            const std::string& o = species[j].name;
            if (o == s) {
                if (named(i) && named(j)) {
                    refuse("is also the name of species[" + std::to_string(j) +
                           "]; give every species its own name (output columns and observables go by name)");
                }
                // One of the two is called by its number: point at the name the user wrote.
                const std::size_t at = named(i) ? i : j, unnamed = named(i) ? j : i;
                fail(root.ctx(), name_node(at), key(at),
                     "species name '" + s + "' is also what species[" + std::to_string(unnamed) +
                         "] is called, having no name (species are called by their number); rename species[" +
                         std::to_string(at) + "] or name species[" + std::to_string(unnamed) + "]");
            }
            if (s == o + "_err" || o == s + "_err") {
                refuse("collides with the error columns of species '" + (s.size() < o.size() ? s : o) + "' (T_" +
                       (s.size() < o.size() ? s : o) + "_err); rename it");
            }
        }
    }
}

void read_world(const TableReader& root, WorldDef& w) {
    {
        std::int64_t seed = static_cast<std::int64_t>(w.seed);
        root.read_int("seed", seed, 0, std::numeric_limits<std::int64_t>::max());
        w.seed = static_cast<std::uint64_t>(seed);
    }
    {
        const TableReader r = root.sub("box");
        r.only({"lx", "ly", "eta0", "aspect"});
        r.read("lx", w.lx);
        r.read("ly", w.ly);
        r.read("eta0", w.eta0);
        r.read("aspect", w.aspect);
        r.require(w.lx >= 0.0, "lx", "must be >= 0 (0 = from eta0)");
        r.require(w.ly >= 0.0, "ly", "must be >= 0 (0 = from eta0)");
        r.require((w.lx > 0.0) == (w.ly > 0.0), w.lx > 0.0 ? "ly" : "lx", "give both lx and ly, or neither");
        r.require(w.eta0 > 0.0 && w.eta0 < 0.9069, "eta0", "must be in (0, 0.9069)");
        r.require(w.aspect > 0.0, "aspect", "must be > 0");
    }
    {
        const TableReader r = root.sub("particles");
        r.only({"n"});
        r.read("n", w.n_total, 0);
    }
    {
        const toml::node* n = root.get("species");
        if (n != nullptr) {
            const toml::array* arr = n->as_array();
            if (arr == nullptr || arr->empty() || !arr->is_array_of_tables()) {
                fail(root.ctx(), n, "species", "expected one or more [[species]] tables");
            }
            w.species.clear();
            for (std::size_t i = 0; i < arr->size(); ++i) {
                const TableReader r(root.ctx(), arr->get(i)->as_table(), "species[" + std::to_string(i) + "]");
                r.only({"name", "mass", "diameter", "count", "fraction", "inertia_factor"});
                SpeciesDef s;
                r.read("name", s.name);
                r.read("mass", s.mass);
                r.read("diameter", s.diameter);
                r.read("count", s.count, 0);
                r.read("fraction", s.fraction);
                r.read("inertia_factor", s.inertia_factor);
                r.require(s.mass > 0.0, "mass", "must be > 0");
                r.require(s.diameter > 0.0, "diameter", "must be > 0");
                r.require(s.fraction >= 0.0 && s.fraction <= 1.0, "fraction", "must be in [0, 1]");
                r.require(s.inertia_factor > 0.0 && s.inertia_factor <= 1.0, "inertia_factor", "must be in (0, 1]");
                w.species.push_back(s);
            }
        }
        // A single species given neither count nor fraction is the whole gas.
        if (w.species.size() == 1 && w.species[0].count == 0 && w.species[0].fraction == 0.0) {
            w.species[0].fraction = 1.0;
        }
        // An unnamed species is called by its number, as the engine and the output columns call it.
        for (std::size_t i = 0; i < w.species.size(); ++i)
            if (w.species[i].name.empty()) w.species[i].name = std::to_string(i + 1);
        check_species_names(root, w.species);
    }
    {
        const TableReader r = root.sub("restitution");
        r.only({"alpha", "alpha_t"});
        read_matrix(r, "alpha", w.alpha_all, w.alpha, 0.0, 1.0);
        read_matrix(r, "alpha_t", w.alpha_t_all, w.alpha_t, -1.0, 1.0);
        const std::size_t ns = w.species.size();
        r.require(w.alpha.empty() || w.alpha.size() == ns * ns, "alpha", "matrix size must match the number of species");
        r.require(w.alpha_t.empty() || w.alpha_t.size() == ns * ns, "alpha_t", "matrix size must match the number of species");
    }
    {
        const TableReader r = root.sub("walls");
        r.only({"kind", "velocity", "temperature", "redraw_tangential", "amplitude", "frequency", "phase", "bottom",
                "top"});
        WallDef both = w.bottom;
        read_wall(r, both);
        w.bottom = both;
        w.top = both;
        const TableReader b = r.sub("bottom");
        b.only({"kind", "velocity", "temperature", "redraw_tangential", "amplitude", "frequency", "phase"});
        read_wall(b, w.bottom);
        const TableReader t = r.sub("top");
        t.only({"kind", "velocity", "temperature", "redraw_tangential", "amplitude", "frequency", "phase"});
        read_wall(t, w.top);
        if ((w.bottom.kind == WallKind::Periodic) != (w.top.kind == WallKind::Periodic)) {
            fail(r.ctx(), r.get("bottom") ? r.get("bottom") : r.get("top"), "walls",
                 "periodic in y needs both walls periodic");
        }
    }
    root.read("gravity", w.gravity);
    root.require(w.gravity >= 0.0 && std::isfinite(w.gravity), "gravity", "must be >= 0 (acceleration along -y)");
    {
        const TableReader r = root.sub("initial");
        r.only({"temperature", "placement", "velocities", "given"});
        r.read("temperature", w.initial.temperature);
        r.require(w.initial.temperature > 0.0, "temperature", "must be > 0");
        read_choice(r, "placement", "placement", kPlacements, w.initial.placement);
        // [initial.given] position = [[x, y], ...], velocity = [[vx, vy], ...], omega = [w, ...]
        const TableReader g = r.sub("given");
        g.only({"position", "velocity", "omega"});
        auto read_vecs = [&](std::string_view k, std::vector<Vec2>& out) {
            const toml::node* n = g.get(k);
            if (n == nullptr) return;
            const toml::array* a = n->as_array();
            if (a == nullptr) fail(g.ctx(), n, g.key(k), "expected an array of [x, y] pairs");
            out.clear();
            for (const auto& e : *a) {
                const toml::array* xy = e.as_array();
                if (xy == nullptr || xy->size() != 2) fail(g.ctx(), &e, g.key(k), "expected an array of [x, y] pairs");
                out.push_back({g.as_double(*xy->get(0), g.key(k)), g.as_double(*xy->get(1), g.key(k))});
            }
        };
        read_vecs("position", w.initial.given.position);
        read_vecs("velocity", w.initial.given.velocity);
        g.read("omega", w.initial.given.omega);
        if (w.initial.placement == Placement::Given && w.initial.given.position.empty()) {
            fail(r.ctx(), r.get("placement"), r.key("placement"), "placement = \"given\" needs [initial.given] position");
        }
        read_choice(r, "velocities", "velocities", kVelocityStarts, w.initial.velocities);
    }
    {
        const TableReader r = root.sub("driving");
        r.only({"kind", "strength", "convention", "kick_rate", "remove_drift"});
        read_choice(r, "kind", "driving", kDrivings, w.driving.kind);
        r.read("strength", w.driving.strength);
        read_choice(r, "convention", "convention", kConventions, w.driving.convention);
        r.read("kick_rate", w.driving.kick_rate);
        r.read("remove_drift", w.driving.remove_drift);
        r.require(w.driving.strength > 0.0, "strength", "must be > 0");
        r.require(w.driving.kick_rate > 0.0, "kick_rate", "must be > 0");
    }
    {
        const TableReader r = root.sub("engine");
        r.only({"validate_every", "overlap_tolerance", "cell_occupancy", "collapse_dt", "collapse_streak", "tc"});
        r.read("validate_every", w.engine.validate_every);
        r.read("overlap_tolerance", w.engine.overlap_tolerance);
        r.read("cell_occupancy", w.engine.cell_occupancy);
        r.read("collapse_dt", w.engine.collapse_dt);
        {
            std::int64_t streak = w.engine.collapse_streak;
            r.read_int("collapse_streak", streak, 2, std::numeric_limits<std::uint32_t>::max());
            w.engine.collapse_streak = static_cast<std::uint32_t>(streak);
        }
        r.read("tc", w.engine.tc);
        r.require(w.engine.overlap_tolerance >= 0.0, "overlap_tolerance", "must be >= 0");
        r.require(w.engine.cell_occupancy > 0.0, "cell_occupancy", "must be > 0");
        r.require(w.engine.collapse_dt >= 0.0, "collapse_dt", "must be >= 0");
        r.require(w.engine.tc >= 0.0, "tc", "must be >= 0 (0 = off)");
    }
}

// Built-in values that differ from the definition structs' zero-means-derive defaults; they are those
// of assets/presets/default.toml (the paper's default gas), which presets_test compares key by key.
constexpr double kDefaultAlpha = 0.9;            // restitution.alpha: the paper's section III gas
constexpr std::size_t kDefaultN = 500;           // particles.n: the paper's N
constexpr double kDefaultAverageTime = 40000.0;  // average.time when neither time nor collisions is given

// out/<run file name without .toml>: the folder each preset names, so runs of different files do
// not write into one folder.
std::string default_output_dir(const std::string& run_file) {
    const std::string stem = std::filesystem::path(run_file).stem().string();
    return stem.empty() ? std::string("out") : "out/" + stem;
}

void read_run_control(const TableReader& root, RunFile& run) {
    {
        const TableReader r = root.sub("steady");
        r.only({"window_time", "windows", "tolerance", "min_time", "max_time"});
        auto& s = run.steady;
        r.read("window_time", s.window_time);
        r.read("windows", s.windows);
        r.read("tolerance", s.tolerance);
        r.read("min_time", s.min_time);
        r.read("max_time", s.max_time);
        r.require(s.window_time >= 0.0, "window_time", "must be >= 0 (0 = derived)");
        r.require(s.windows >= 1 && s.windows <= 1000, "windows", "must be in [1, 1000]");
        r.require(s.tolerance > 0.0 && s.tolerance < 1.0, "tolerance", "must be in (0, 1)");
        r.require(s.min_time >= 0.0, "min_time", "must be >= 0");
        r.require(s.max_time >= 0.0, "max_time", "must be >= 0 (0 = 50 windows)");
    }
    {
        const TableReader r = root.sub("average");
        r.only({"time", "collisions", "sample_interval", "blocks"});
        auto& a = run.average;
        r.read("time", a.time);
        r.read("collisions", a.collisions);
        r.read("sample_interval", a.sample_interval);
        r.read("blocks", a.blocks);
        r.require(a.time >= 0.0, "time", "must be >= 0");
        r.require(a.sample_interval >= 0.0, "sample_interval", "must be >= 0 (0 = derived)");
        r.require(a.blocks >= 2 && a.blocks <= 10000, "blocks", "must be in [2, 10000]");
        if (a.time == 0.0 && a.collisions == 0) a.time = kDefaultAverageTime;
    }
    {
        const TableReader r = root.sub("observables");
        r.only({"bins", "mid_cell", "bulk", "flatness", "fit_window", "cy_slices", "cx_slices", "pdf_bins",
                "pdf_range", "gx", "gx_halfwidth", "alpha1d_range", "tail_range", "beta_range"});
        auto& o = run.observables;
        r.read("bins", o.bins);
        r.read("mid_cell", o.mid_cell);
        r.read("bulk", o.bulk);
        r.read("flatness", o.flatness);
        r.read("fit_window", o.fit_window);
        r.read("cy_slices", o.cy_slices);
        r.read("cx_slices", o.cx_slices);
        r.read("pdf_bins", o.pdf_bins);
        r.read("pdf_range", o.pdf_range);
        r.read("gx", o.gx);
        r.read("gx_halfwidth", o.gx_halfwidth);
        r.read("alpha1d_range", o.alpha1d_range);
        r.read("tail_range", o.tail_range);
        r.read("beta_range", o.beta_range);
        r.require(o.bins >= 1 && o.bins <= 100000, "bins", "must be in [1, 100000]");
        auto unit = [](std::pair<double, double> p) { return p.first >= 0.0 && p.second <= 1.0; };
        r.require(unit(o.mid_cell), "mid_cell", "must lie within [0, 1] (units of L)");
        r.require(unit(o.bulk), "bulk", "must lie within [0, 1] (units of L)");
        r.require(unit(o.flatness), "flatness", "must lie within [0, 1] (units of L)");
        r.require(unit(o.fit_window), "fit_window", "must lie within [0, 1] (units of L)");
        r.require(o.cy_slices >= 1 && o.cy_slices <= 1000, "cy_slices", "must be in [1, 1000]");
        r.require(o.cx_slices >= 1 && o.cx_slices <= 1000, "cx_slices", "must be in [1, 1000]");
        r.require(o.pdf_bins >= 2 && o.pdf_bins <= 100000, "pdf_bins", "must be in [2, 100000]");
        r.require(o.pdf_range > 0.0, "pdf_range", "must be > 0");
        for (double g : o.gx) r.require(g > 0.0, "gx", "windows must be > 0");
        r.require(o.gx_halfwidth > 0.0 && o.gx_halfwidth < 1.0, "gx_halfwidth", "must be in (0, 1)");
        r.require(o.tail_range.first >= 1.0, "tail_range", "the tail starts at alpha_1d >= 1");
        r.require(o.beta_range.first >= 0.0, "beta_range", "beta is >= 0");
    }
    {
        const TableReader r = root.sub("output");
        r.only({"dir", "progress", "progress_interval"});
        run.output.dir = default_output_dir(run.path);
        r.read("dir", run.output.dir);
        read_choice(r, "progress", "progress mode", kProgressModes, run.output.progress);
        r.read("progress_interval", run.output.progress_interval);
        r.require(run.output.progress_interval > 0.0, "progress_interval", "must be > 0");
        r.require(!run.output.dir.empty(), "dir", "must not be empty");
    }
}

// ---------------------------------------------------------------------------------------------
// --set key=value

// Splits "walls.bottom.kind" / "species[1].mass" into path components; an index is "[n]".
std::vector<std::string> split_key(const std::string& key) {
    std::vector<std::string> out;
    std::string cur;
    for (std::size_t i = 0; i < key.size(); ++i) {
        const char c = key[i];
        if (c == '.') {
            if (!cur.empty()) out.push_back(cur);
            cur.clear();
        } else if (c == '[') {
            if (!cur.empty()) out.push_back(cur);
            cur = "[";
        } else if (c == ']') {
            cur += c;
            out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}


// Applies "key=value" (spaces around key and value ignored); `label` names it in messages (the flag
// that stands for it; empty = "--set key").
void apply_override(toml::table& root, const std::string& assignment, const std::string& flag_label) {
    const auto eq = assignment.find('=');
    const std::string key = eq == std::string::npos ? trim(assignment) : assignment_key(assignment);
    const std::string label = flag_label.empty() ? "--set " + key : flag_label;
    if (eq == std::string::npos || key.empty()) {
        throw UsageError("--set " + assignment + ": expected key=value, e.g. --set restitution.alpha=0.8");
    }
    const std::string text = trim(assignment.substr(eq + 1));
    toml::table parsed;
    bool is_toml = true;
    try {
        parsed = toml::parse("v = " + text);
    } catch (const toml::parse_error&) {
        is_toml = false;
    }
    auto path = split_key(key);
    for (auto& part : path) part = trim(part);
    if (path.empty() || std::any_of(path.begin(), path.end(), [](const std::string& p) { return p.empty(); })) {
        throw UsageError(label + ": malformed key (dotted names, e.g. walls.bottom.kind or species[1].mass)");
    }

    toml::node* cur = &root;
    for (std::size_t p = 0; p + 1 < path.size(); ++p) {
        const std::string& part = path[p];
        if (part.front() == '[') {
            toml::array* arr = cur->as_array();
            // An index is a number: "species[x]" must not quietly mean species[0].
            const std::string digits = part.back() == ']' ? trim(part.substr(1, part.size() - 2)) : "";
            std::size_t idx = 0;
            const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), idx);
            if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) {
                throw UsageError(label + ": the index in " + part + " must be a number >= 0, e.g. species[1]");
            }
            if (arr == nullptr || idx > arr->size()) {
                throw UsageError(label + ": no such element " + part +
                                 (arr == nullptr ? "" : " (there are " + std::to_string(arr->size()) +
                                                            "; the next one, [" + std::to_string(arr->size()) +
                                                            "], adds one)"));
            }
            if (idx == arr->size()) arr->push_back(toml::table{});
            cur = arr->get(idx);
        } else {
            toml::table* t = cur->as_table();
            if (t == nullptr) throw UsageError(label + ": '" + part + "' is not a table");
            if (t->get(part) == nullptr) {
                // An index next means an array of tables.
                if (path[p + 1].front() == '[') t->insert(part, toml::array{});
                else t->insert(part, toml::table{});
            }
            cur = t->get(part);
        }
    }
    toml::table* t = cur->as_table();
    if (t == nullptr || path.back().front() == '[') throw UsageError(label + ": not a key of a table");
    if (is_toml) {
        t->insert_or_assign(path.back(), *parsed.get("v"));
    } else {
        t->insert_or_assign(path.back(), text);
    }
}

// Engine parameter names (DefinitionError::parameter) -> run-file keys.
std::string run_file_key(const std::string& parameter) {
    static const std::map<std::string, std::string> keys = {
        {"alpha", "restitution.alpha"}, {"alpha_t", "restitution.alpha_t"},
        {"alpha_all", "restitution.alpha"}, {"alpha_t_all", "restitution.alpha_t"},
        {"lx", "box.lx"}, {"ly", "box.ly"}, {"eta0", "box.eta0"}, {"aspect", "box.aspect"},
        {"n_total", "particles.n"}, {"species", "species"}, {"seed", "seed"},
        {"initial.temperature", "initial.temperature"}, {"initial.placement", "initial.placement"},
        {"bottom", "walls.bottom"}, {"top", "walls.top"},
    };
    if (auto it = keys.find(parameter); it != keys.end()) return it->second;
    if (parameter.starts_with("bottom.") || parameter.starts_with("top.")) return "walls." + parameter;
    if (parameter.starts_with("engine.") || parameter.starts_with("species")) return parameter;
    return parameter;
}

// --n: the composition the run file resolves to at its own [particles] n (counts fixed, fractions
// sharing the rest, as vg::resolve() splits them) becomes number fractions of n disks. Scaling the
// counts alone would turn A count = 100, B fraction = 0.5 (n = 200: 100 + 100) into 267 + 133 at
// n = 400 instead of 200 + 200.
void scale_composition(const std::string& label, WorldDef& w, std::size_t n) {
    double fixed = 0.0, fsum = 0.0;
    for (const auto& s : w.species) {
        if (s.count > 0) fixed += static_cast<double>(s.count);
        else fsum += s.fraction;
    }
    const double rest = std::max(static_cast<double>(w.n_total) - fixed, 0.0);
    if (fixed > 0.0 && fsum > 0.0 && rest == 0.0) {
        throw UsageError(label + ": the run file gives " + fmt(fixed) + " disks by species count and its particles.n = " +
                         std::to_string(w.n_total) +
                         " leaves none for the species given by fraction, so there is no composition to scale; "
                         "raise particles.n in the run file, or give every species a count");
    }
    const double total = fixed + (fsum > 0.0 ? rest : 0.0);
    for (auto& s : w.species) {
        if (s.count > 0) s.fraction = static_cast<double>(s.count) / total;
        else if (fsum > 0.0) s.fraction = fixed > 0.0 ? rest * s.fraction / fsum / total : s.fraction / fsum;
        s.count = 0;
    }
    w.n_total = n;
}

// Energy enters through sawtooth and sinusoidal walls and white-noise driving, and leaves only
// through inelastic collisions (alpha_ij < 1), rotational loss (rough disks with |alpha_t_ij| < 1)
// and thermal walls. With a source and no sink it grows without bound: no steady state, and the
// collision rate, hence the cost of each time unit, grows with it (the run never ends). Only this
// clear case is refused; every other combination has a sink.
void require_steady_state(const Context& ctx, const toml::table& table, const WorldDef& w) {
    if (w.bottom.kind == WallKind::Thermal || w.top.kind == WallKind::Thermal) return;
    std::string sources;
    auto add = [&](const std::string& s) { sources += (sources.empty() ? "" : " and ") + s; };
    auto injects = [](WallKind k) { return k == WallKind::Sawtooth || k == WallKind::Sinusoidal; };
    if (injects(w.bottom.kind) && injects(w.top.kind) && w.bottom.kind == w.top.kind) {
        add(std::string(to_string(w.bottom.kind)) + " walls");
    } else {
        if (injects(w.bottom.kind)) add(std::string("a ") + to_string(w.bottom.kind) + " bottom wall");
        if (injects(w.top.kind)) add(std::string("a ") + to_string(w.top.kind) + " top wall");
    }
    if (w.driving.kind == Driving::WhiteNoise) add("white-noise driving");
    if (sources.empty()) return;
    auto every = [](const std::vector<double>& m, double scalar, auto pred) {
        return m.empty() ? pred(scalar) : std::all_of(m.begin(), m.end(), pred);
    };
    if (!every(w.alpha, w.alpha_all, [](double a) { return a == 1.0; })) return;
    if (!every(w.alpha_t, w.alpha_t_all, [](double a) { return a == -1.0 || a == 1.0; })) return;
    const bool smooth = every(w.alpha_t, w.alpha_t_all, [](double a) { return a == -1.0; });
    const std::string key = "restitution.alpha";
    fail(ctx, table.at_path(key).node(), key,
         std::string("every alpha_ij = 1 (elastic disks") + (smooth ? "" : ", alpha_t = +-1: no rotational loss") +
             ") with " + sources +
             " and no thermal wall: nothing dissipates the energy put in, so it grows without bound and there is "
             "no steady state to measure; lower alpha below 1 (the paper's gas has 0.9), or make a wall thermal "
             "(walls.kind = \"thermal\")");
}

RunFile build(const toml::table& table, const std::string& name, const std::vector<std::string>& sets,
              const LoadOptions& options) {
    Context ctx{name, {}};
    for (const auto& f : options.flags)
        for (const auto& a : f.sets) ctx.origins.push_back({assignment_key(a), f.flag});
    for (const auto& a : sets) ctx.origins.push_back({assignment_key(a), "--set " + assignment_key(a)});
    const std::string n_label = options.n_total ? "--n " + std::to_string(*options.n_total) : "";
    if (options.n_total) ctx.origins.push_back({"particles.n", n_label});
    RunFile run;
    run.path = name;
    run.world.n_total = kDefaultN;  // when neither [particles] n nor species counts are given
    run.world.alpha_all = kDefaultAlpha;
    const TableReader root(ctx, &table, "");
    root.only({"title", "seed", "gravity", "box", "particles", "species", "restitution", "walls", "initial", "driving", "engine",
               "steady", "average", "observables", "output"});
    root.read("title", run.title);
    read_world(root, run.world);
    read_run_control(root, run);
    // A box size in the file overrides eta0 (documented there), but an eta0 typed on the command line
    // must not be ignored without a word.
    for (const auto& a : sets) {
        if (assignment_key(a) == "box.eta0" && run.world.lx > 0.0) {
            throw UsageError("--set box.eta0: the box size is given (box.lx x box.ly = " + fmt(run.world.lx) +
                             " x " + fmt(run.world.ly) +
                             "), so eta0 would be ignored; add --set box.lx=0 --set box.ly=0 to derive the box "
                             "from eta0, or use --eta0");
        }
    }
    if (options.n_total) scale_composition(n_label, run.world, *options.n_total);
    if (auto err = check(run.world)) {
        const std::string key = run_file_key(err->parameter);
        // After --n, a species left with no disk is the flag's doing.
        if (options.n_total && (err->parameter == "n_total" || err->parameter.ends_with(".fraction"))) {
            throw UsageError(n_label + ": " + err->message + " (parameter " + err->parameter + ")");
        }
        // Point at the line of the key when the file has it.
        const toml::node* at = table.at_path(key).node();
        throw UsageError(where(ctx, at, key) + ": " + err->message + " (parameter " + err->parameter + ")");
    }
    if (options.require_steady_state) require_steady_state(ctx, table, run.world);
    return run;
}

}  // namespace

std::string assignment_key(const std::string& assignment) { return trim(assignment.substr(0, assignment.find('='))); }

RunFile parse_run_file(const std::string& toml_text, const std::string& name, const std::vector<std::string>& sets,
                       const LoadOptions& options) {
    toml::table table;
    try {
        table = toml::parse(toml_text, name);
    } catch (const toml::parse_error& e) {
        throw UsageError(name + ":" + std::to_string(e.source().begin.line) + ": malformed TOML: " +
                         std::string(e.description()));
    }
    for (const auto& f : options.flags)
        for (const auto& a : f.sets) apply_override(table, a, f.flag);
    for (const auto& a : sets) apply_override(table, a, "");
    return build(table, name, sets, options);
}

RunFile load_run_file(const std::string& path, const std::vector<std::string>& sets, const LoadOptions& options) {
    namespace fs = std::filesystem;
    // A folder opens as an empty stream on Linux, which would read as an empty run file.
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) throw UsageError(path + ": no such run file");
    if (fs::is_directory(st)) throw UsageError(path + ": is a folder, not a run file; give a .toml file");
    if (!fs::is_regular_file(st)) throw UsageError(path + ": not a regular file; give a .toml run file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UsageError(path + ": cannot read run file (permission denied?)");
    std::stringstream text;
    text << in.rdbuf();
    if (in.bad()) throw UsageError(path + ": error while reading the run file");
    return parse_run_file(text.str(), path, sets, options);
}

const char* to_string(WallKind kind) {
    return name_of(kWallKinds, kind);
}

namespace {
nlohmann::json wall_json(const WallDef& w) {
    return {{"kind", to_string(w.kind)}, {"velocity", w.velocity}, {"temperature", w.temperature},
            {"redraw_tangential", w.redraw_tangential}, {"amplitude", w.amplitude}, {"frequency", w.frequency},
            {"phase", w.phase}};
}
nlohmann::json pair_json(std::pair<double, double> p) {
    return nlohmann::json::array({p.first, p.second});
}
}  // namespace

nlohmann::json to_json(const RunFile& run) {
    const WorldDef& w = run.world;
    nlohmann::json species = nlohmann::json::array();
    for (const auto& s : w.species) {
        species.push_back({{"name", s.name}, {"mass", s.mass}, {"diameter", s.diameter}, {"count", s.count},
                           {"fraction", s.fraction}, {"inertia_factor", s.inertia_factor}});
    }
    nlohmann::json j;
    j["title"] = run.title;
    j["seed"] = w.seed;
    j["gravity"] = w.gravity;
    j["box"] = {{"lx", w.lx}, {"ly", w.ly}, {"eta0", w.eta0}, {"aspect", w.aspect}};
    j["particles"] = {{"n", w.n_total}};
    j["species"] = species;
    j["restitution"] = {{"alpha", w.alpha.empty() ? nlohmann::json(w.alpha_all) : nlohmann::json(w.alpha)},
                        {"alpha_t", w.alpha_t.empty() ? nlohmann::json(w.alpha_t_all) : nlohmann::json(w.alpha_t)}};
    j["walls"] = {{"bottom", wall_json(w.bottom)}, {"top", wall_json(w.top)}};
    j["initial"] = {{"temperature", w.initial.temperature},
                    {"placement", name_of(kPlacements, w.initial.placement)},
                    {"given_particles", w.initial.given.position.size()},
                    {"velocities", name_of(kVelocityStarts, w.initial.velocities)}};
    j["driving"] = {{"kind", name_of(kDrivings, w.driving.kind)},
                    {"strength", w.driving.strength},
                    {"convention", name_of(kConventions, w.driving.convention)},
                    {"kick_rate", w.driving.kick_rate},
                    {"remove_drift", w.driving.remove_drift}};
    j["engine"] = {{"validate_every", w.engine.validate_every}, {"overlap_tolerance", w.engine.overlap_tolerance},
                   {"cell_occupancy", w.engine.cell_occupancy}, {"collapse_dt", w.engine.collapse_dt},
                   {"collapse_streak", w.engine.collapse_streak}, {"tc", w.engine.tc}};
    j["steady"] = {{"window_time", run.steady.window_time}, {"windows", run.steady.windows},
                   {"tolerance", run.steady.tolerance}, {"min_time", run.steady.min_time},
                   {"max_time", run.steady.max_time}};
    j["average"] = {{"time", run.average.time}, {"collisions", run.average.collisions},
                    {"sample_interval", run.average.sample_interval}, {"blocks", run.average.blocks}};
    const auto& o = run.observables;
    j["observables"] = {{"bins", o.bins}, {"mid_cell", pair_json(o.mid_cell)}, {"bulk", pair_json(o.bulk)},
                        {"flatness", pair_json(o.flatness)}, {"fit_window", pair_json(o.fit_window)},
                        {"cy_slices", o.cy_slices}, {"cx_slices", o.cx_slices}, {"pdf_bins", o.pdf_bins},
                        {"pdf_range", o.pdf_range}, {"gx", o.gx}, {"gx_halfwidth", o.gx_halfwidth},
                        {"alpha1d_range", pair_json(o.alpha1d_range)}, {"tail_range", pair_json(o.tail_range)},
                        {"beta_range", pair_json(o.beta_range)}};
    j["output"] = {{"dir", run.output.dir},
                   {"progress", name_of(kProgressModes, run.output.progress)},
                   {"progress_interval", run.output.progress_interval}};
    return j;
}

}  // namespace vg::app
