#include "app/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace vg::app {

std::string shortest(double x) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

std::string toml_float(double x) {
    std::string t = shortest(x);
    if (t.find_first_of(".eEn") == std::string::npos) t += ".0";  // "n": inf and nan stay as they are
    return t;
}

std::string significant(double x, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    return buf;
}

std::string fixed(double x, int decimals) {
    char buf[352];  // the longest %f of a double (1.8e308) with a few decimals
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    return buf;
}

std::string csv_number(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", x);
    return buf;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace vg::app
