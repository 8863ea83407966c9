#include "app/compare/run_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "app/cli_errors.hpp"

namespace vg::app::compare {
namespace {

void flatten(const nlohmann::json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) flatten(v, prefix.empty() ? k : prefix + "." + k, out);
    } else {
        out[prefix] = j.dump();
    }
}

std::vector<ParameterDifference> differing_parameters(const std::vector<RunFolder>& runs) {
    std::vector<std::map<std::string, std::string>> flat(runs.size());
    std::map<std::string, bool> keys;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        flatten(runs[r].parameters, "", flat[r]);
        for (const auto& [k, v] : flat[r]) keys[k] = true;
    }
    std::vector<ParameterDifference> out;
    for (const auto& [key, unused] : keys) {
        if (key.rfind("output.", 0) == 0) continue;  // where and how a run was written
        ParameterDifference d{key, {}};
        for (const auto& f : flat) {
            const auto it = f.find(key);
            d.values.push_back(it == f.end() ? "(absent)" : it->second);
        }
        if (std::any_of(d.values.begin(), d.values.end(),
                        [&](const std::string& v) { return v != d.values[0]; }))
            out.push_back(std::move(d));
    }
    return out;
}

// Same rows, and x values equal up to one scale factor (the slices of boxes of other heights).
void check_grids(const Table& a, const Table& b, const RunFolder& ra, const RunFolder& rb) {
    const std::string where = a.file + " of " + ra.path.string() + " and " + rb.path.string();
    if (a.x.size() != b.x.size()) {
        throw UsageError(where + " have " + std::to_string(a.x.size()) + " and " +
                         std::to_string(b.x.size()) +
                         " rows: compare runs made with the same [observables] settings");
    }
    if (a.x.empty()) return;
    const double sa = a.x.back(), sb = b.x.back();
    for (std::size_t i = 0; i < a.x.size(); ++i) {
        const double xa = sa != 0 ? a.x[i] / sa : a.x[i], xb = sb != 0 ? b.x[i] / sb : b.x[i];
        if (std::fabs(xa - xb) > 1e-6 * std::max(1.0, std::fabs(xa))) {
            throw UsageError(where + " have different " + a.x_name + " grids (row " + std::to_string(i + 1) +
                             "): compare runs made with the same [observables] settings");
        }
    }
}

const Column* find_column(const Table& t, const std::string& name) {
    for (const Column& c : t.columns)
        if (c.name == name) return &c;
    return nullptr;
}

const Table* find_table(const RunFolder& r, const std::string& file) {
    for (const Table& t : r.tables)
        if (t.file == file) return &t;
    return nullptr;
}

bool same_z(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::isnan(a[i]) != std::isnan(b[i])) return false;
        if (!std::isnan(a[i]) && std::fabs(a[i] - b[i]) > 1e-6 * std::max(1.0, std::fabs(a[i]))) return false;
    }
    return true;
}

// Velocity tables are filled at every sample tick, so a disk that has not collided since the last
// tick is counted again: their Poisson errors run low like block errors do (measured over 20 seed
// pairs: |z| > 3 in 0.9% of cx points, t with 18 dof gives 0.8%, a normal 0.27%). They get the
// block errors' Student t. Tables filled once per collision (alpha1d*, beta) are Poisson (0.2%).
bool counted_at_every_sample(const std::string& file) {
    for (const char* f : {"distributions/cx.csv", "distributions/cx_slices.csv",
                          "distributions/cy_slices.csv", "distributions/omega.csv"})
        if (file == f) return true;
    return false;
}

double error_dof(const RunFolder& r) {
    return r.blocks >= 2 ? r.blocks - 1.0 : kExactErrors;
}

}  // namespace

RunComparison compare_runs(const std::vector<RunFolder>& runs, const CompareSettings& settings) {
    if (runs.size() < 2) throw UsageError("compare needs at least two run folders");
    if (!(settings.tolerance_sigmas > 0) || !std::isfinite(settings.tolerance_sigmas))
        throw UsageError("--tolerance must be a positive number of sigmas");
    if (!(settings.error_scale >= 1.0) || !std::isfinite(settings.error_scale))
        throw UsageError("--error-scale must be a number >= 1 (it inflates the error bars)");
    RunComparison c;
    c.settings = settings;
    for (const RunFolder& r : runs) c.runs.push_back(r.path.string());
    c.parameters = differing_parameters(runs);
    const RunFolder& ref = runs[0];

    for (std::size_t b = 1; b < runs.size(); ++b) {
        const RunFolder& other = runs[b];
        for (const Table& ta : ref.tables) {
            const Table* tb = find_table(other, ta.file);
            if (tb == nullptr) {
                c.not_compared.push_back(ta.file + ": only in " + ref.path.string());
                continue;
            }
            check_grids(ta, *tb, ref, other);
            const bool profile = ta.file == "profiles.csv";
            for (const Column& ca : ta.columns) {
                const Column* cb = find_column(*tb, ca.name);
                if (cb == nullptr) {
                    c.not_compared.push_back(ta.file + ":" + ca.name + ": only in " + ref.path.string());
                    continue;
                }
                QuantityComparison q;
                q.kind = profile ? QuantityKind::Profile : QuantityKind::Distribution;
                q.file = ta.file;
                q.column = ca.name;
                q.against = b;
                q.x_name = ta.x_name;
                // Profiles carry block errors; histograms Poisson errors, exact for independent counts.
                const bool t_errors = profile || counted_at_every_sample(ta.file);
                const double dof_a = t_errors ? error_dof(ref) : kExactErrors;
                const double dof_b = t_errors ? error_dof(other) : kExactErrors;
                // z = (run - reference) / combined error.
                q.deviation = deviation({cb->value, cb->error, dof_b}, {ca.value, ca.error, dof_a},
                                        settings.error_scale);
                if (q.deviation.compared == 0) {
                    c.not_compared.push_back(q.name() +
                                             ": no point with a finite value and error bar in both runs");
                    continue;
                }
                q.at = ta.x[q.deviation.largest];
                c.quantities.push_back(std::move(q));
            }
            for (const Column& cb : tb->columns)
                if (find_column(ta, cb.name) == nullptr)
                    c.not_compared.push_back(ta.file + ":" + cb.name + ": only in " + other.path.string());
        }
        for (const Table& tb : other.tables)
            if (find_table(ref, tb.file) == nullptr)
                c.not_compared.push_back(tb.file + ": only in " + other.path.string());
        for (const Scalar& sa : ref.scalars) {
            const auto sb = std::find_if(other.scalars.begin(), other.scalars.end(),
                                         [&](const Scalar& s) { return s.name == sa.name; });
            if (sb == other.scalars.end()) {
                c.not_compared.push_back("summary.json:" + sa.name + ": only in " + ref.path.string());
                continue;
            }
            QuantityComparison q;
            q.kind = QuantityKind::Scalar;
            q.file = "summary.json";
            q.column = sa.name;
            q.against = b;
            q.deviation = deviation({{sb->value}, {sb->error}, error_dof(other)},
                                    {{sa.value}, {sa.error}, error_dof(ref)}, settings.error_scale);
            if (q.deviation.compared == 0) continue;  // e.g. Tr = 0 +- 0 of smooth disks in both
            c.quantities.push_back(std::move(q));
        }
    }

    // Repeats (a column that is a multiple of another; the files keep 10 digits) are shown but not
    // counted again.
    if (settings.with_chi2) {
        for (QuantityComparison& q : c.quantities)
            q.deviation.p_value = std::min(1.0, 2.0 * std::min(q.deviation.p_max, q.deviation.p_chi2));
    }
    for (std::size_t i = 0; i < c.quantities.size(); ++i) {
        QuantityComparison& q = c.quantities[i];
        for (std::size_t j = 0; j < i && q.counted; ++j) {
            const QuantityComparison& p = c.quantities[j];
            if (p.counted && p.against == q.against && p.file == q.file &&
                same_z(p.deviation.z, q.deviation.z))
                q.counted = false;
        }
        if (q.counted) ++c.counted;
    }
    c.family_level = level_of_sigmas(settings.tolerance_sigmas);
    c.threshold = sidak_level(c.family_level, static_cast<double>(std::max<std::size_t>(c.counted, 1)));
    double p_min = 1.0;
    for (QuantityComparison& q : c.quantities) {
        if (!q.counted) continue;
        p_min = std::min(p_min, q.deviation.p_value);
        q.differs = q.deviation.p_value < c.threshold;
        c.differ = c.differ || q.differs;
    }
    c.overall_p = sidak(p_min, static_cast<double>(std::max<std::size_t>(c.counted, 1)));
    return c;
}

std::vector<const QuantityComparison*> by_significance(const RunComparison& c) {
    std::vector<const QuantityComparison*> out;
    for (const auto& q : c.quantities) out.push_back(&q);
    std::stable_sort(out.begin(), out.end(), [](const QuantityComparison* a, const QuantityComparison* b) {
        if (a->deviation.p_value != b->deviation.p_value) return a->deviation.p_value < b->deviation.p_value;
        return a->deviation.max_abs_z > b->deviation.max_abs_z;
    });
    return out;
}

}  // namespace vg::app::compare
