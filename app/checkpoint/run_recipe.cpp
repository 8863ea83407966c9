#include "app/checkpoint/run_recipe.hpp"

#include <fstream>
#include <sstream>

#include "app/cli_errors.hpp"
#include "app/preset_search.hpp"

namespace vg::app {
namespace {

template <class T>
void put_optional(ByteWriter& out, const std::optional<T>& v) {
    out.put<std::uint8_t>(v.has_value());
    if (v) out.put(*v);
}
template <class T>
std::optional<T> get_optional(ByteReader& in, const char* what) {
    if (!in.get_bool(what)) return std::nullopt;
    return in.get<T>(what);
}
void put_strings(ByteWriter& out, const std::vector<std::string>& v) {
    out.put<std::uint64_t>(v.size());
    for (const auto& s : v) out.put_string(s);
}
std::vector<std::string> get_strings(ByteReader& in, const char* what) {
    std::vector<std::string> v(in.count(8, what));
    for (auto& s : v) s = in.get_string(what);
    return v;
}

}  // namespace

RunRecipe make_recipe(const RunOptions& options) {
    RunRecipe r{options};
    r.options.stop_at.reset();
    if (r.options.run_file_text) return r;
    load_with_flags(options);  // every message about the file and the flags, as `run` gives them
    const std::string path = find_run_file(options.run_file);
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) throw UsageError(path + ": cannot read the run file");
    r.options.run_file = path;
    r.options.run_file_text = text.str();
    return r;
}

RunFile load_recipe(const RunRecipe& recipe) {
    return load_with_flags(recipe.options);
}

void save_recipe(ByteWriter& out, const RunRecipe& recipe) {
    const RunOptions& o = recipe.options;
    out.tag("RCPE");
    out.put_string(o.run_file);
    out.put_string(o.run_file_text.value_or(""));
    out.put_string(o.out);
    put_strings(out, o.sets);
    put_optional(out, o.seed);
    put_optional<std::uint64_t>(out, o.n ? std::optional<std::uint64_t>(*o.n) : std::nullopt);
    put_optional(out, o.eta0);
    put_optional(out, o.alpha);
    put_optional(out, o.average_time);
    put_optional<std::int32_t>(out, o.bins ? std::optional<std::int32_t>(*o.bins) : std::nullopt);
    out.put<std::uint64_t>(o.more_flags.size());
    for (const auto& f : o.more_flags) {
        out.put_string(f.flag);
        put_strings(out, f.sets);
    }
    put_optional(out, o.trajectory_every);
    put_optional(out, o.checkpoint_every);
}

RunRecipe load_recipe_bytes(ByteReader& in) {
    in.expect_tag("RCPE");
    RunRecipe r;
    RunOptions& o = r.options;
    o.run_file = in.get_string("run file name");
    o.run_file_text = in.get_string("run file text");
    o.out = in.get_string("output folder");
    o.sets = get_strings(in, "--set overrides");
    o.seed = get_optional<std::uint64_t>(in, "--seed");
    if (auto n = get_optional<std::uint64_t>(in, "--n")) o.n = static_cast<std::size_t>(*n);
    o.eta0 = get_optional<double>(in, "--eta0");
    o.alpha = get_optional<double>(in, "--alpha");
    o.average_time = get_optional<double>(in, "--average-time");
    if (auto b = get_optional<std::int32_t>(in, "--bins")) o.bins = *b;
    o.more_flags.resize(in.count(16, "flags"));
    for (auto& f : o.more_flags) {
        f.flag = in.get_string("flag");
        f.sets = get_strings(in, "flag");
    }
    o.trajectory_every = get_optional<double>(in, "--trajectory-every");
    o.checkpoint_every = get_optional<double>(in, "--checkpoint-every");
    return r;
}

}  // namespace vg::app
