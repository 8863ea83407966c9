#include "app/run_file/toml_reader.hpp"

#include <cmath>
#include <limits>

#include "app/cli_errors.hpp"

namespace vg::app::reading {
namespace {

std::string join(const std::string& prefix, std::string_view key) {
    return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

}  // namespace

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

void fail(const Context& ctx, const toml::node* node, const std::string& key, const std::string& what) {
    throw UsageError(where(ctx, node, key) + ": " + what);
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

const char* type_name(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::table:
            return "a table";
        case toml::node_type::array:
            return "an array";
        case toml::node_type::string:
            return "a string";
        case toml::node_type::integer:
            return "an integer";
        case toml::node_type::floating_point:
            return "a number";
        case toml::node_type::boolean:
            return "a boolean";
        default:
            return "a date/time";
    }
}

void TableReader::only(std::initializer_list<std::string_view> allowed) const {
    if (table_ == nullptr) return;
    for (auto&& [k, v] : *table_) {
        bool ok = false;
        for (auto a : allowed) ok = ok || (k.str() == a);
        if (!ok) {
            std::string list;
            for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
            if (k.source().begin.line > 0) {
                throw UsageError(ctx_.file + ":" + std::to_string(k.source().begin.line) + ": unknown key '" +
                                 join(prefix_, k.str()) + "' (allowed here: " + list + ")");
            }
            fail(ctx_, &v, join(prefix_, k.str()), "unknown key (allowed here: " + list + ")");
        }
    }
}

std::string TableReader::key(std::string_view k) const {
    return join(prefix_, k);
}

TableReader TableReader::sub(std::string_view k) const {
    const toml::node* n = get(k);
    if (n == nullptr) return TableReader(ctx_, nullptr, key(k));
    if (!n->is_table()) fail(ctx_, n, key(k), std::string("expected a table, found ") + type_name(*n));
    return TableReader(ctx_, n->as_table(), key(k));
}

void TableReader::read(std::string_view k, double& out) const {
    const toml::node* n = get(k);
    if (n == nullptr) return;
    out = as_double(*n, key(k));
}

double TableReader::as_double(const toml::node& n, const std::string& full) const {
    if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
    if (n.is_floating_point()) {
        const double v = n.as_floating_point()->get();
        if (!std::isfinite(v)) fail(ctx_, &n, full, "expected a finite number, found " + shortest(v));
        return v;
    }
    fail(ctx_, &n, full, std::string("expected a number, found ") + type_name(n));
}

void TableReader::read(std::string_view k, int& out) const {
    std::int64_t v = out;
    read_int(k, v, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
    out = static_cast<int>(v);
}

void TableReader::read(std::string_view k, std::uint64_t& out) const {
    const toml::node* n = get(k);
    if (n == nullptr) return;
    std::int64_t v = 0;
    read_int(k, v, 0, std::numeric_limits<std::int64_t>::max());
    out = static_cast<std::uint64_t>(v);
}

void TableReader::read(std::string_view k, std::size_t& out, int /*tag*/) const {
    const toml::node* n = get(k);
    if (n == nullptr) return;
    std::int64_t v = 0;
    read_int(k, v, 0, std::numeric_limits<std::int64_t>::max());
    out = static_cast<std::size_t>(v);
}

void TableReader::read_int(std::string_view k, std::int64_t& out, std::int64_t lo, std::int64_t hi) const {
    const toml::node* n = get(k);
    if (n == nullptr) return;
    if (!n->is_integer()) fail(ctx_, n, key(k), std::string("expected an integer, found ") + type_name(*n));
    const std::int64_t v = n->as_integer()->get();
    if (v < lo || v > hi) {
        fail(ctx_, n, key(k),
             "value " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
                 std::to_string(hi) + "]");
    }
    out = v;
}

void TableReader::read(std::string_view k, bool& out) const {
    const toml::node* n = get(k);
    if (n == nullptr) return;
    if (!n->is_boolean())
        fail(ctx_, n, key(k), std::string("expected true or false, found ") + type_name(*n));
    out = n->as_boolean()->get();
}

void TableReader::read(std::string_view k, std::string& out) const {
    const toml::node* n = get(k);
    if (n == nullptr) return;
    if (!n->is_string()) fail(ctx_, n, key(k), std::string("expected a string, found ") + type_name(*n));
    out = n->as_string()->get();
}

void TableReader::read(std::string_view k, std::pair<double, double>& out) const {
    const toml::node* n = get(k);
    if (n == nullptr) return;
    const toml::array* a = n->as_array();
    if (a == nullptr || a->size() != 2) fail(ctx_, n, key(k), "expected an array of two numbers [lo, hi]");
    out = {as_double(*a->get(0), key(k)), as_double(*a->get(1), key(k))};
    if (!(out.first < out.second)) fail(ctx_, n, key(k), "expected lo < hi");
}

void TableReader::read(std::string_view k, std::vector<double>& out) const {
    const toml::node* n = get(k);
    if (n == nullptr) return;
    const toml::array* a = n->as_array();
    if (a == nullptr)
        fail(ctx_, n, key(k), std::string("expected an array of numbers, found ") + type_name(*n));
    out.clear();
    for (const auto& e : *a) out.push_back(as_double(e, key(k)));
}

}  // namespace vg::app::reading
