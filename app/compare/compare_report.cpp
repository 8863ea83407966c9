#include "app/compare/compare_report.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace vg::app::compare {
namespace {

std::string kind_name(QuantityKind k) {
    switch (k) {
        case QuantityKind::Profile:
            return "profile";
        case QuantityKind::Distribution:
            return "distribution";
        default:
            return "scalar";
    }
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// JSON has no infinity or nan: those are written as strings.
nlohmann::json number(double v) {
    if (std::isfinite(v)) return v;
    return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

}  // namespace

void print_report(const RunComparison& c, std::ostream& out, std::size_t rows) {
    // Repeats of a column above (not counted) are left out of the table; compare.json has them.
    out << "vibrogas compare: " << c.runs.size() << " runs, reference " << c.runs[0] << '\n';
    if (!c.parameters.empty()) {
        out << "  differing parameters:\n";
        for (const ParameterDifference& d : c.parameters) {
            out << "    " << d.key << ":";
            for (std::size_t r = 0; r < d.values.size(); ++r) out << (r ? " | " : " ") << d.values[r];
            out << '\n';
        }
    }
    const auto sorted = by_significance(c);
    out << "  largest deviations, z = (run - reference) / combined error, p corrected within the quantity:\n";
    char line[320];
    for (const QuantityKind kind :
         {QuantityKind::Profile, QuantityKind::Distribution, QuantityKind::Scalar}) {
        std::snprintf(line, sizeof line, "    %-48s %4s %9s %16s %9s %10s\n",
                      kind == QuantityKind::Profile        ? "profiles"
                      : kind == QuantityKind::Distribution ? "distributions"
                                                           : "summary scalars",
                      "run", "max|z|", "at", "chi2/pt", "p");
        out << line;
        std::size_t shown = 0;
        for (const QuantityComparison* q : sorted) {
            if (q->kind != kind || !q->counted) continue;
            if (!q->differs && shown >= rows) break;  // every one that differs, and `rows` at least
            ++shown;
            const std::string at =
                kind == QuantityKind::Scalar ? std::string("-") : q->x_name + " = " + fmt("%.4g", q->at);
            std::snprintf(line, sizeof line, "    %-48s %4zu %9.3g %16s %9.3g %10.3g %s\n", q->name().c_str(),
                          q->against + 1, q->deviation.max_abs_z, at.c_str(), q->deviation.chi2_per_point,
                          q->deviation.p_value, q->differs ? "DIFFERS" : "");
            out << line;
        }
        if (shown == 0) out << "    (none)\n";
    }
    out << "  rule: differ when a p-value < 1 - (1 - " << fmt("%.3g", c.family_level) << ")^(1/" << c.counted
        << ") = " << fmt("%.3g", c.threshold) << " (" << fmt("%g", c.settings.tolerance_sigmas)
        << " sigma family-wise over " << c.counted << " comparisons; error bars x"
        << fmt("%g", c.settings.error_scale) << ")\n";
    std::size_t differing = 0;
    for (const auto& q : c.quantities) differing += q.differs ? 1 : 0;
    out << "  verdict: " << (c.differ ? "DIFFER" : "agree") << " (" << differing << " of " << c.counted
        << " comparisons beyond the threshold; overall p = " << fmt("%.3g", c.overall_p) << ")\n";
}

nlohmann::json report_json(const RunComparison& c) {
    nlohmann::json j;
    j["runs"] = c.runs;
    j["reference"] = c.runs[0];
    j["rule"] = {{"tolerance_sigmas", c.settings.tolerance_sigmas},
                 {"error_scale", c.settings.error_scale},
                 {"family_level", c.family_level},
                 {"comparisons", c.counted},
                 {"threshold", c.threshold},
                 {"description",
                  "each comparison's p_value is p_max = 1 - (1 - p_min)^n over its n points (Student-t with "
                  "Welch-Satterthwaite dof for block errors, normal for per-collision histograms; with_chi2: "
                  "min(1, 2 min(p_max, p_chi2))); the runs differ when a "
                  "counted p_value is below threshold = 1 - (1 - family_level)^(1/comparisons)"}};
    nlohmann::json params = nlohmann::json::array();
    for (const auto& d : c.parameters) params.push_back({{"key", d.key}, {"values", d.values}});
    j["differing_parameters"] = params;
    nlohmann::json qs = nlohmann::json::array();
    for (const QuantityComparison* q : by_significance(c)) {
        nlohmann::json e{{"name", q->name()},
                         {"file", q->file},
                         {"column", q->column},
                         {"kind", kind_name(q->kind)},
                         {"run", c.runs[q->against]},
                         {"points", q->deviation.compared},
                         {"max_abs_z", number(q->deviation.max_abs_z)},
                         {"chi2_per_dof", number(q->deviation.chi2_per_point)},
                         {"p_chi2", q->deviation.p_chi2},
                         {"neighbour_correlation", q->deviation.neighbour_correlation},
                         {"p_max", q->deviation.p_max},
                         {"p_value", q->deviation.p_value},
                         {"counted", q->counted},
                         {"differs", q->differs}};
        if (q->kind != QuantityKind::Scalar) {
            e["at"] = {{q->x_name, q->at}};
            nlohmann::json z = nlohmann::json::array();
            for (double v : q->deviation.z) z.push_back(std::isnan(v) ? nlohmann::json(nullptr) : number(v));
            e["z"] = z;
        }
        qs.push_back(std::move(e));
    }
    j["quantities"] = qs;
    j["not_compared"] = c.not_compared;
    j["overall_p"] = c.overall_p;
    j["verdict"] = c.differ ? "differ" : "agree";
    return j;
}

}  // namespace vg::app::compare
