// The runs of a sweep (app/sweep/plan.hpp).
#include "app/sweep/plan.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <set>

#include "app/cli_errors.hpp"

namespace vg::app {
namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// Splits at the commas outside [], {} and quotes.
std::vector<std::string> split_values(const std::string& list) {
    std::vector<std::string> out;
    std::string cur;
    int depth = 0;
    char quote = 0;
    for (char c : list) {
        if (quote != 0) {
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '[' || c == '{') {
            ++depth;
        } else if (c == ']' || c == '}') {
            --depth;
        } else if (c == ',' && depth == 0) {
            out.push_back(trim(cur));
            cur.clear();
            continue;
        }
        cur += c;
    }
    out.push_back(trim(cur));
    return out;
}

template <class T>
T parse_number(const std::string& label, const std::string& text, const char* expected) {
    T v{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size())
        throw UsageError(label + ": '" + text + "' is not " + expected);
    return v;
}

std::uint64_t whole(const std::string& label, const std::string& text, std::uint64_t lo, std::uint64_t hi) {
    const auto v = parse_number<std::uint64_t>(label, text, "a whole number");
    if (v < lo || v > hi) {
        throw UsageError(label + ": must be a whole number from " + std::to_string(lo) + " to " +
                         std::to_string(hi) + ", got " + text);
    }
    return v;
}

constexpr std::uint64_t kMaxSeed = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());

// Adds one --vary value to the options: a short name through the run flag it names (so it stands
// for the same keys), any other key as an assignment.
void apply_value(RunOptions& o, const std::string& key, const std::string& value) {
    const std::string label = "--vary " + key + "=" + value;
    RunOptions one;  // only this flag, to read the assignments it stands for
    if (key == "alpha") {
        one.alpha = parse_number<double>(label, value, "a number");
    } else if (key == "eta0") {
        one.eta0 = parse_number<double>(label, value, "a number");
    } else if (key == "average-time" || key == "average_time") {
        one.average_time = parse_number<double>(label, value, "a number");
    } else if (key == "bins") {
        one.bins = static_cast<int>(whole(label, value, 1, 1u << 20));
    } else if (key == "seed") {
        one.seed = whole(label, value, 0, kMaxSeed);
    } else if (key == "n") {
        o.n = whole(label, value, 1, std::uint64_t{1} << 31);
        return;
    } else {
        o.more_flags.push_back({label, {key + "=" + value}});
        return;
    }
    for (auto& f : flag_overrides(one)) o.more_flags.push_back({label, std::move(f.sets)});
}

}  // namespace

VaryAxis parse_vary(const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) {
        throw UsageError(
            "--vary " + text +
            ": expected KEY=v1,v2,..., e.g. --vary restitution.alpha=0.8,0.9 or --vary alpha=0.8,0.9");
    }
    VaryAxis axis{trim(text.substr(0, eq)), {}};
    if (axis.key.empty()) throw UsageError("--vary " + text + ": no key before '='");
    if (trim(text.substr(eq + 1)).empty())
        throw UsageError("--vary " + text + ": the list of values is empty; give KEY=v1,v2,...");
    axis.values = split_values(text.substr(eq + 1));
    std::set<std::string> seen;
    for (const auto& v : axis.values) {
        if (v.empty()) throw UsageError("--vary " + text + ": an empty value in the list (two commas?)");
        // The value is part of a folder name.
        if (v.find('/') != std::string::npos)
            throw UsageError("--vary " + text + ": a value may not contain '/' (it names a folder)");
        if (!seen.insert(v).second)
            throw UsageError("--vary " + text + ": the value " + v + " is listed twice");
    }
    return axis;
}

std::vector<SweepPoint> sweep_points(const std::vector<VaryAxis>& axes, bool zip) {
    std::set<std::string> keys;
    for (const auto& a : axes)
        if (!keys.insert(a.key).second)
            throw UsageError("--vary " + a.key + " is given twice; give one list");
    std::vector<std::vector<std::size_t>> picks;  // value index per axis, per point
    if (axes.empty()) {
        picks.emplace_back();
    } else if (zip) {
        for (const auto& a : axes) {
            if (a.values.size() != axes.front().values.size()) {
                throw UsageError("--zip: --vary " + a.key + " has " + std::to_string(a.values.size()) +
                                 " values but --vary " + axes.front().key + " has " +
                                 std::to_string(axes.front().values.size()) +
                                 "; zipped lists must have equal lengths");
            }
        }
        for (std::size_t i = 0; i < axes.front().values.size(); ++i) picks.emplace_back(axes.size(), i);
    } else {
        std::vector<std::size_t> idx(axes.size(), 0);
        while (true) {
            picks.push_back(idx);
            std::size_t k = axes.size();
            while (k > 0 && ++idx[k - 1] == axes[k - 1].values.size()) idx[--k] = 0;
            if (k == 0) break;
        }
    }
    std::vector<SweepPoint> points;
    for (const auto& pick : picks) {
        SweepPoint p;
        for (std::size_t a = 0; a < axes.size(); ++a) {
            p.values.emplace_back(axes[a].key, axes[a].values[pick[a]]);
            p.folder += (a == 0 ? "" : ",") + axes[a].key + "=" + axes[a].values[pick[a]];
        }
        if (p.folder.empty()) p.folder = "base";
        if (p.folder.size() > 200) {
            throw UsageError("--vary: the folder name " + p.folder.substr(0, 60) +
                             "... is longer than 200 characters; vary fewer keys or shorter values");
        }
        points.push_back(std::move(p));
    }
    return points;
}

SweepPlan plan_sweep(const RunOptions& base, const std::vector<VaryAxis>& axes, bool zip, int replicas,
                     const std::filesystem::path& out) {
    if (replicas < 1) throw UsageError("--replicas " + std::to_string(replicas) + ": give at least 1");
    SweepPlan plan;
    plan.axes = axes;
    plan.points = sweep_points(axes, zip);
    plan.replicas = replicas;
    plan.out = out;
    // A --set of a varied key would give every point the same value.
    for (const auto& a : axes) {
        RunOptions one;  // the keys this axis sets (a short name stands for one or more)
        apply_value(one, a.key, a.values.front());
        std::vector<std::string> keys;
        if (one.n) keys.emplace_back("particles.n");
        for (const auto& f : one.more_flags)
            for (const auto& set : f.sets) keys.push_back(assignment_key(set));
        for (const auto& s : base.sets) {
            if (std::find(keys.begin(), keys.end(), assignment_key(s)) != keys.end())
                throw UsageError("--set " + s + " sets a key that --vary " + a.key + " varies; drop one");
        }
    }
    for (std::size_t p = 0; p < plan.points.size(); ++p) {
        RunOptions o = base;
        o.out.clear();
        for (const auto& [key, value] : plan.points[p].values) apply_value(o, key, value);
        const RunFile point_run = load_with_flags(o);
        const std::uint64_t seed0 = point_run.world.seed;
        if (seed0 > kMaxSeed - static_cast<std::uint64_t>(replicas - 1)) {
            throw UsageError("--replicas " + std::to_string(replicas) + ": seeds " + std::to_string(seed0) +
                             " + r pass 2^63 - 1, the largest a run file holds; give a smaller seed");
        }
        for (int r = 0; r < replicas; ++r) {
            SweepRun run;
            run.index = plan.runs.size();
            run.point = p;
            run.replica = r;
            run.seed = seed0 + static_cast<std::uint64_t>(r);
            run.dir = out / plan.points[p].folder / ("rep" + std::to_string(r));
            run.run = point_run;
            run.run.world.seed = run.seed;
            run.run.output.dir = run.dir.string();
            run.run.output.progress = ProgressMode::None;
            run.options = o;
            run.options.seed = run.seed;
            run.options.out = run.dir.string();
            plan.runs.push_back(std::move(run));
        }
    }
    return plan;
}

}  // namespace vg::app
