#include "app/sweep/summary_scalars.hpp"

#include <cmath>

namespace vg::app {
namespace {

double number(const nlohmann::json& j) {
    return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// JSON pointer escaping (RFC 6901) of one key.
std::string escaped(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

void walk(const nlohmann::json& obj, const std::string& name, const std::string& at,
          std::vector<SummaryScalar>& out) {
    for (const auto& [key, v] : obj.items()) {
        if (name.empty() && key == "replica_spread") continue;
        const std::string n = name.empty() ? key : name + "." + key;
        const std::string p = at + "/" + escaped(key);
        if (v.is_object() && v.contains("value") && v.contains("error")) {
            out.push_back({n, number(v["value"]), number(v["error"]), p + "/value", p + "/error"});
        } else if (v.is_object()) {
            walk(v, n, p, out);
        } else if (v.is_number() || v.is_null()) {
            if (key.ends_with("_error") && obj.contains(key.substr(0, key.size() - 6))) continue;  // an error
            SummaryScalar s{n, number(v), std::numeric_limits<double>::quiet_NaN(), p, ""};
            if (obj.contains(key + "_error")) {
                s.error = number(obj[key + "_error"]);
                s.error_at = at + "/" + escaped(key + "_error");
            }
            out.push_back(s);
        }
    }
}

}  // namespace

std::vector<SummaryScalar> summary_scalars(const nlohmann::json& summary) {
    std::vector<SummaryScalar> out;
    if (!summary.is_object()) return out;
    walk(summary, "", "", out);
    if (summary.contains("replica_spread")) {
        const auto& spread = summary["replica_spread"];
        for (auto& s : out)
            if (s.error_at.empty() && spread.contains(s.name)) {
                s.error = number(spread[s.name]);
                s.error_at = "/replica_spread/" + escaped(s.name);
            }
    }
    return out;
}

}  // namespace vg::app
