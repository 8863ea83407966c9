#pragma once
// Enum values <-> the names users type and files record: one table per enum, read both ways, so a
// new enumerator needs one new row (and a value missing from its table reads as "?", which the
// tests of each table catch), never a second switch to keep in step.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

// engine/, render/ and app/ all name their enums through it (header only, no dependencies).
namespace vg {

// One named value. The first name of a value is the one written out and listed in messages; later
// names of the same value are accepted aliases.
template <class E>
struct Choice {
    std::string_view name;
    E value;
};

template <class E, std::size_t N>
const char* name_of(const Choice<E> (&choices)[N], E value) {
    for (const auto& c : choices)
        if (c.value == value) return c.name.data();  // string literals: NUL-terminated
    return "?";
}

template <class E, std::size_t N>
std::optional<E> value_of(const Choice<E> (&choices)[N], std::string_view name) {
    for (const auto& c : choices)
        if (c.name == name) return c.value;
    return std::nullopt;
}

// Whether `c` is the first (written) name of its value rather than an alias.
template <class E, std::size_t N>
bool is_primary(const Choice<E> (&choices)[N], const Choice<E>& c) {
    return c.name == name_of(choices, c.value);
}

// The first names, in table order, for messages: "a, b or c" (last = " or ") or "a, b, c"
// (last = ", ").
template <class E, std::size_t N>
std::string list_names(const Choice<E> (&choices)[N], std::string_view last = " or ") {
    std::string names[N];
    std::size_t count = 0;
    for (const auto& c : choices)
        if (is_primary(choices, c)) names[count++] = std::string(c.name);
    std::string out;
    for (std::size_t i = 0; i < count; ++i) {
        if (i > 0) out += i + 1 == count ? std::string(last) : std::string(", ");
        out += names[i];
    }
    return out;
}

}  // namespace vg
