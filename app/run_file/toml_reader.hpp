#pragma once
// Reading the tables of a run file (internal to app/run_file/): typed reads with range checks,
// unknown keys refused, and every message located as "file:line: key 'a.b': what is wrong", or by
// the flag or --set that gave the key when it has no line.

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "app/number_format.hpp"
#include "engine/enum_names.hpp"

namespace vg::app::reading {

// A key set on the command line (it has no source line) and how the user typed it.
struct Origin {
    std::string key;    // dotted key, e.g. "restitution.alpha"
    std::string label;  // "--set restitution.alpha" or the flag, "--alpha 0.8"
};

struct Context {
    std::string file;
    std::vector<Origin> origins;  // in the order applied: the last one has the last word
};

// "file:line: key 'a.b'", or the label of the command-line origin of the key, or "file: key 'a.b'".
std::string where(const Context& ctx, const toml::node* node, const std::string& key);

// Throws UsageError "<where>: <what>".
[[noreturn]] void fail(const Context& ctx, const toml::node* node, const std::string& key,
                       const std::string& what);

std::string trim(const std::string& s);

// "a table", "an integer", ... for messages.
const char* type_name(const toml::node& n);

// A table being read: remembers which keys were used so that any other key is reported.
class TableReader {
  public:
    TableReader(const Context& ctx, const toml::table* table, std::string prefix)
        : ctx_(ctx), table_(table), prefix_(std::move(prefix)) {}

    // Fails on any key not in `allowed`.
    void only(std::initializer_list<std::string_view> allowed) const;

    const toml::node* get(std::string_view key) const {
        return table_ == nullptr ? nullptr : table_->get(key);
    }
    std::string key(std::string_view k) const;
    const Context& ctx() const { return ctx_; }

    // The sub-table k (an empty reader when absent); fails when k is not a table.
    TableReader sub(std::string_view k) const;

    // Every read leaves `out` unchanged when the key is absent.
    void read(std::string_view k, double& out) const;
    // Every number of a run file is finite: TOML's inf and nan would make a time that never passes
    // or a histogram of NaN (an inf averaging time, window or PDF range).
    double as_double(const toml::node& n, const std::string& full) const;
    void read(std::string_view k, int& out) const;
    void read(std::string_view k, std::uint64_t& out) const;
    void read(std::string_view k, std::size_t& out, int /*tag*/) const;
    void read_int(std::string_view k, std::int64_t& out, std::int64_t lo, std::int64_t hi) const;
    void read(std::string_view k, bool& out) const;
    void read(std::string_view k, std::string& out) const;
    void read(std::string_view k, std::pair<double, double>& out) const;  // [lo, hi], lo < hi
    void read(std::string_view k, std::vector<double>& out) const;

    // Range checks on values already read (report at the key's line).
    void require(bool ok, std::string_view k, const std::string& what) const {
        if (!ok) fail(ctx_, get(k), key(k), what);
    }

  private:
    const Context& ctx_;
    const toml::table* table_;
    std::string prefix_;
};

// Reads string key k into out when present and not empty; any other name fails with
// "unknown <what> '<name>' (<the names>)".
template <class E, std::size_t N>
void read_choice(const TableReader& r, std::string_view k, std::string_view what,
                 const Choice<E> (&choices)[N], E& out) {
    std::string s;
    r.read(k, s);
    if (s.empty()) return;
    if (const auto v = value_of(choices, s)) {
        out = *v;
        return;
    }
    fail(r.ctx(), r.get(k), r.key(k),
         "unknown " + std::string(what) + " '" + s + "' (" + list_names(choices, ", ") + ")");
}

}  // namespace vg::app::reading
