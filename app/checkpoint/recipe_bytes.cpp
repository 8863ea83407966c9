// A RunRecipe as bytes, inside a checkpoint's META section (app/checkpoint/run_recipe.hpp).
#include "app/checkpoint/run_recipe.hpp"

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
