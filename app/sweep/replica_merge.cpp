// Merging replicas (app/sweep/replica_merge.hpp).
#include "app/sweep/replica_merge.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/output_files.hpp"
#include "app/run/manifest.hpp"
#include "app/run/summary.hpp"
#include "app/sweep/result_table.hpp"
#include "app/sweep/summary_scalars.hpp"

namespace vg::app {

namespace fs = std::filesystem;

MeanError mean_and_error(const std::vector<double>& values) {
    double sum = 0.0;
    std::size_t n = 0;
    for (double v : values)
        if (std::isfinite(v)) {
            sum += v;
            ++n;
        }
    const double nan = std::nan("");
    if (n == 0) return {nan, nan, 0};
    const double mean = sum / static_cast<double>(n);
    if (n < 2) return {mean, nan, n};
    double ss = 0.0;
    for (double v : values)
        if (std::isfinite(v)) ss += (v - mean) * (v - mean);
    const double s = std::sqrt(ss / static_cast<double>(n - 1));
    return {mean, s / std::sqrt(static_cast<double>(n)), n};
}

namespace {

// Means and spread of the tables, column by column and row by row.
ResultTable merge_tables(const std::vector<ResultTable>& parts, const std::vector<fs::path>& files) {
    ResultTable out = parts.front();
    for (std::size_t r = 1; r < parts.size(); ++r) {
        const auto& p = parts[r];
        bool same = p.x_name == out.x_name && p.x == out.x && p.columns.size() == out.columns.size();
        for (std::size_t c = 0; same && c < p.columns.size(); ++c)
            same = p.columns[c].name == out.columns[c].name;
        if (!same) {
            throw std::runtime_error("cannot merge " + files[r].string() + " with " + files[0].string() +
                                     ": other bins or columns");
        }
    }
    std::vector<double> v(parts.size()), e(parts.size());
    for (std::size_t c = 0; c < out.columns.size(); ++c) {
        for (std::size_t k = 0; k < out.x.size(); ++k) {
            bool any_error = false;
            for (std::size_t r = 0; r < parts.size(); ++r) {
                v[r] = parts[r].columns[c].value[k];
                any_error = any_error || !std::isnan(parts[r].columns[c].error[k]);
            }
            const MeanError m = mean_and_error(v);
            out.columns[c].value[k] = m.mean;
            out.columns[c].error[k] = any_error ? m.error : std::nan("");
        }
    }
    return out;
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
    std::ostringstream s;  // (a stream: GCC 12 -O3 warns falsely on operator+ chains, PR 105329)
    for (std::size_t i = 0; i < seeds.size(); ++i) s << (i == 0 ? "" : " ") << seeds[i];
    return s.str();
}

nlohmann::json read_json(const fs::path& p) {
    std::ifstream in(p);
    if (!in) throw std::runtime_error("cannot read " + p.string());
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(p.string() + ": " + e.what());
    }
}

// Arrays of numbers of equal length in every part: element-wise means (rep 0's layout otherwise).
void average_arrays(nlohmann::json& merged, const std::vector<const nlohmann::json*>& parts) {
    if (merged.is_object()) {
        for (auto& [key, v] : merged.items()) {
            std::vector<const nlohmann::json*> sub;
            for (const auto* p : parts) sub.push_back(p->contains(key) ? &(*p)[key] : nullptr);
            if (std::find(sub.begin(), sub.end(), nullptr) != sub.end()) continue;
            average_arrays(v, sub);
        }
        return;
    }
    if (!merged.is_array()) return;
    for (const auto* p : parts)
        if (!p->is_array() || p->size() != merged.size()) return;
    for (std::size_t i = 0; i < merged.size(); ++i) {
        if (!merged[i].is_number()) continue;
        std::vector<double> v;
        for (const auto* p : parts) v.push_back((*p)[i].is_number() ? (*p)[i].get<double>() : std::nan(""));
        merged[i] = json_number(mean_and_error(v).mean);
    }
}

nlohmann::json merge_summaries(const std::vector<nlohmann::json>& parts) {
    nlohmann::json merged = parts.front();
    std::vector<const nlohmann::json*> ptrs;
    for (const auto& p : parts) ptrs.push_back(&p);
    average_arrays(merged, ptrs);
    std::vector<std::map<std::string, double>> values(parts.size());
    for (std::size_t r = 0; r < parts.size(); ++r)
        for (const auto& s : summary_scalars(parts[r])) values[r][s.name] = s.value;
    nlohmann::json spread = nlohmann::json::object();
    for (const auto& s : summary_scalars(parts.front())) {
        std::vector<double> v;
        for (const auto& m : values) v.push_back(m.contains(s.name) ? m.at(s.name) : std::nan(""));
        const MeanError me = mean_and_error(v);
        merged[nlohmann::json::json_pointer(s.value_at)] = json_number(me.mean);
        if (s.error_at.empty())
            spread[s.name] = json_number(me.error);
        else
            merged[nlohmann::json::json_pointer(s.error_at)] = json_number(me.error);
    }
    bool complete = true;
    for (const auto& p : parts) complete = complete && p.value("complete", false);
    merged["complete"] = complete;
    merged["replica_spread"] = spread;
    merged["replicas"] = parts.size();
    return merged;
}

}  // namespace

void merge_replicas(const std::vector<fs::path>& dirs, const std::vector<std::uint64_t>& seeds,
                    const fs::path& out_dir) {
    if (dirs.empty()) throw std::runtime_error("no replica to merge into " + out_dir.string());
    const std::size_t r = dirs.size();
    require_writable_dir(out_dir / "distributions", "merged");
    std::ostringstream note;
    note << "standard error of the mean between the " << r << " replicas (sample standard deviation / sqrt("
         << r << ")), over those with a finite value; nan with fewer than two";
    const std::string spread_note = note.str();

    // distributions/*.csv: every table of replica 0, in name order.
    std::vector<fs::path> tables;
    for (const auto& entry : fs::directory_iterator(dirs.front() / "distributions"))
        if (entry.path().extension() == ".csv") tables.push_back(entry.path().filename());
    std::sort(tables.begin(), tables.end());
    for (const auto& name : tables) {
        std::vector<ResultTable> parts;
        std::vector<fs::path> files;
        for (const auto& d : dirs) {
            files.push_back(d / "distributions" / name);
            parts.push_back(read_result_table(files.back()));
        }
        const ResultTable m = merge_tables(parts, files);
        obs::PdfTable t = to_pdf_table(m, name.stem().string());
        std::ostringstream d;
        d << t.description << " [mean of " << r << " replicas, seeds " << seeds_text(seeds)
          << "; errors: " << spread_note << "]";
        t.description = d.str();
        // Statistics: means; those printed with an error get the spread as theirs.
        for (auto& s : t.stats) {
            std::vector<double> v;
            for (const auto& p : parts) {
                const obs::PdfTable pt = to_pdf_table(p, t.name);
                double x = std::nan("");
                for (const auto& ps : pt.stats)
                    if (ps.name == s.name) x = ps.value;
                v.push_back(x);
            }
            const MeanError me = mean_and_error(v);
            s.value = me.mean;
            if (s.error != 0.0 && !std::isnan(s.error)) s.error = me.error;
        }
        write_file_atomic((out_dir / "distributions" / name).string(), pdf_csv(t));
    }

    // profiles.csv
    {
        std::vector<ResultTable> parts;
        std::vector<fs::path> files;
        for (const auto& d : dirs) {
            files.push_back(d / "profiles.csv");
            parts.push_back(read_result_table(files.back()));
        }
        const ResultTable m = merge_tables(parts, files);
        obs::Profiles p;
        p.y = m.x;
        p.columns = m.columns;
        std::ostringstream head;
        head << "merged: mean of " << r << " replicas (seeds " << seeds_text(seeds) << ")";
        std::vector<std::string> notes = {head.str(), "<col>_err: " + spread_note};
        for (const auto& c : parts.front().comments)
            if (!c.starts_with("<col>_err")) notes.push_back("replica 0: " + c);
        write_file_atomic((out_dir / "profiles.csv").string(), profiles_csv(p, notes));
    }

    // summary.json, then run.json
    std::vector<nlohmann::json> summaries, manifests;
    for (const auto& d : dirs) {
        summaries.push_back(read_json(d / "summary.json"));
        manifests.push_back(read_json(d / "run.json"));
    }
    const nlohmann::json summary = merge_summaries(summaries);
    write_json((out_dir / "summary.json").string(), summary);

    nlohmann::json manifest;
    for (const char* k :
         {"program", "version", "git_revision", "run_file", "parameters", "resolved", "derived"})
        if (manifests.front().contains(k)) manifest[k] = manifests.front()[k];
    manifest["parameters"].erase("seed");  // one per replica, below
    manifest["merged_from"] = nlohmann::json::array();
    for (const auto& d : dirs) manifest["merged_from"].push_back(fs::relative(d, out_dir).string());
    manifest["seeds"] = seeds;
    manifest["replicas"] = r;
    manifest["errors"] = spread_note;
    manifest["finished_utc"] = utc_now();
    manifest["complete"] = summary["complete"];
    manifest["status"] = summary["complete"].get<bool>() ? "complete" : "interrupted";
    write_json((out_dir / "run.json").string(), manifest);
}

}  // namespace vg::app
