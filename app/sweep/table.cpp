// sweep.csv (app/sweep/table.hpp).
#include "app/sweep/table.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "app/number_format.hpp"
#include "app/sweep/replica_merge.hpp"
#include "app/sweep/summary_scalars.hpp"

namespace vg::app {

namespace fs = std::filesystem;

namespace {

std::optional<nlohmann::json> read_summary(const fs::path& p) {
    try {
        std::ifstream in(p);
        if (!in) return std::nullopt;
        return nlohmann::json::parse(in);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

}  // namespace

std::vector<PointRow> finish_points(const SweepPlan& plan, const std::vector<RunResult>& results) {
    std::vector<PointRow> rows(plan.points.size());
    for (std::size_t p = 0; p < plan.points.size(); ++p) {
        PointRow& row = rows[p];
        std::vector<fs::path> ok_dirs;
        std::vector<std::uint64_t> ok_seeds;
        std::string reasons;
        RunState worst = RunState::Ok;
        for (const auto& run : plan.runs) {
            if (run.point != p) continue;
            const RunResult& r = results[run.index];
            if (r.state == RunState::Ok) {
                ok_dirs.push_back(run.dir);
                ok_seeds.push_back(run.seed);
                continue;
            }
            if (worst != RunState::Failed) worst = r.state;  // failed > interrupted/not run
            std::ostringstream why;  // (a stream: GCC 12 -O3 warns falsely on operator+ chains)
            if (!reasons.empty()) why << "; ";
            // One run: the status column says how it ended; replicas: which one, and how.
            if (plan.replicas > 1)
                why << "rep" << run.replica << ' ' << to_string(r.state) << (r.reason.empty() ? "" : ": ");
            why << r.reason;
            reasons += why.str();
        }
        row.replicas_ok = static_cast<int>(ok_dirs.size());
        row.reason = reasons;
        const bool all_ok = ok_dirs.size() == static_cast<std::size_t>(plan.replicas);
        if (plan.replicas == 1) {
            row.status = all_ok ? "ok" : to_string(worst);
            if (all_ok) row.summary = read_summary(ok_dirs.front() / "summary.json");
            continue;
        }
        if (ok_dirs.size() < 2) {
            row.status = to_string(worst);
            continue;
        }
        const fs::path merged = plan.out / plan.points[p].folder / "merged";
        try {
            merge_replicas(ok_dirs, ok_seeds, merged);
            row.summary = read_summary(merged / "summary.json");
            row.status = all_ok ? "ok" : "partial";
        } catch (const std::exception& e) {
            row.status = "failed";
            row.reason += row.reason.empty() ? "merge: " : "; merge: ";
            row.reason += e.what();
        }
    }
    return rows;
}

std::string sweep_csv(const SweepPlan& plan, const std::vector<PointRow>& rows) {
    // The scalar columns: every name of every row, in first-seen order.
    std::vector<std::string> names;
    std::map<std::string, std::size_t> known;
    std::vector<std::map<std::string, SummaryScalar>> by_row(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (!rows[i].summary) continue;
        for (auto& s : summary_scalars(*rows[i].summary)) {
            if (!known.contains(s.name)) {
                known[s.name] = names.size();
                names.push_back(s.name);
            }
            by_row[i][s.name] = s;
        }
    }
    std::ostringstream out;
    out << "point";
    for (const auto& a : plan.axes) out << ',' << csv_field(a.key);
    out << ",replicas,replicas_ok,seed,status,reason";
    for (const auto& n : names) out << ',' << csv_field(n) << ',' << csv_field(n + "_err");
    out << '\n';
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const SweepPoint& pt = plan.points[i];
        out << csv_field(pt.folder);
        for (const auto& kv : pt.values) out << ',' << csv_field(kv.second);
        std::uint64_t seed = 0;
        for (const auto& r : plan.runs)
            if (r.point == i && r.replica == 0) seed = r.seed;
        out << ',' << plan.replicas << ',' << rows[i].replicas_ok << ',' << seed << ',' << rows[i].status
            << ',' << csv_field(rows[i].reason);
        for (const auto& n : names) {
            const auto it = by_row[i].find(n);
            if (it == by_row[i].end()) {
                out << ",,";
                continue;
            }
            out << ',' << csv_number(it->second.value) << ',';
            if (!it->second.error_at.empty()) out << csv_number(it->second.error);
        }
        out << '\n';
    }
    return out.str();
}

}  // namespace vg::app
