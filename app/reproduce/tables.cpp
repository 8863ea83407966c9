#include "app/reproduce/tables.hpp"

#include <cmath>
#include <cstdio>

#include "app/reproduce/study_data.hpp"

namespace vg::app::reproduce {
namespace {

std::string cell(double v) {
    if (!std::isfinite(v)) return "";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    return buf;
}

std::string html_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else if (c == '&')
            o += "&amp;";
        else
            o += c;
    }
    return o;
}

MeasuredRow measured_of(const PointData& p) {
    MeasuredRow m{};
    std::tie(m.gamma, m.gamma_err) = summary_value(p, "/gamma");
    std::tie(m.gamma_x, m.gamma_x_err) = summary_value(p, "/gamma_x");
    std::tie(m.gamma_r, m.gamma_r_err) = summary_value(p, "/gamma_r");
    m.error_dof = p.error_dof;
    return m;
}

std::vector<MeasuredRow> measured_rows(const StudyData& s) {
    std::vector<MeasuredRow> rows;
    for (const PointData& p : s.points) rows.push_back(measured_of(p));
    return rows;
}

}  // namespace

ItemOutput table_output(const std::string& name, const std::string& title, const std::string& key_header,
                        const std::vector<PaperRow>& paper, const std::vector<MeasuredRow>& measured) {
    ItemOutput out;
    std::string csv = key_header +
                      ",alpha_t,gamma,gamma_err,gamma_x,gamma_x_err,gamma_r,gamma_r_err,paper_gamma,"
                      "paper_gamma_x,paper_gamma_r\n";
    std::string md = "| " + key_header +
                     " | alpha_t | gamma | gamma_x | gamma_r | paper gamma | paper gamma_x | "
                     "paper gamma_r |\n|---|---|---|---|---|---|---|---|\n";
    std::string html =
        "<table><tr><th>" + key_header +
        "</th><th>&alpha;<sup>t</sup></th><th>&gamma;</th><th>paper</th><th>&gamma;<sub>x</sub></"
        "th><th>paper</th><th>&gamma;<sub>r</sub></th><th>paper</th></tr>\n";
    for (std::size_t i = 0; i < paper.size(); ++i) {
        const PaperRow& r = paper[i];
        const MeasuredRow m =
            i < measured.size() ? measured[i] : MeasuredRow{NAN, NAN, NAN, NAN, NAN, NAN, 1};
        // r.key "0.9,0.8,0.7" fills the three columns alpha_11,alpha_12,alpha_22
        csv += r.key + "," + r.alpha_t + "," + cell(m.gamma) + "," + cell(m.gamma_err) + "," +
               cell(m.gamma_x) + "," + cell(m.gamma_x_err) + "," + cell(m.gamma_r) + "," +
               cell(m.gamma_r_err) + "," + r.gamma + "," + r.gamma_x + "," + r.gamma_r + "\n";
        auto pm = [](double v, double e) {
            return std::isfinite(v) ? cell(v) + " +- " + cell(e) : std::string();
        };
        md += "| " + r.key + " | " + r.alpha_t + " | " + pm(m.gamma, m.gamma_err) + " | " +
              pm(m.gamma_x, m.gamma_x_err) + " | " + pm(m.gamma_r, m.gamma_r_err) + " | " + r.gamma + " | " +
              r.gamma_x + " | " + r.gamma_r + " |\n";
        html += "<tr><td>" + html_escape(r.key) + "</td><td>" + r.alpha_t + "</td>";
        const struct {
            const char* name;
            double v, e;
            const std::string& printed;
        } quantities[] = {{"gamma", m.gamma, m.gamma_err, r.gamma},
                          {"gamma_x", m.gamma_x, m.gamma_x_err, r.gamma_x},
                          {"gamma_r", m.gamma_r, m.gamma_r_err, r.gamma_r}};
        for (const auto& q : quantities) {
            html += "<td>" + pm(q.v, q.e) + "</td><td>" + q.printed + "</td>";
            if (q.printed.empty()) continue;  // the paper leaves it blank (smooth disks: no rotation)
            const PaperComparison c = compare_with_paper(q.v, q.e, m.error_dof, std::stod(q.printed),
                                                         decimals_of(q.printed), kPaperLevel);
            Claim claim;
            claim.statement = title + ", " + key_header + " = " + r.key + ", alpha_t = " + r.alpha_t + ": " +
                              q.name + " = " + q.printed;
            claim.quantity =
                std::string("mid-cell ") + q.name + " minus the paper's, over sqrt(error^2 + rounding^2)";
            claim.threshold = "two-sided p >= " + num(kPaperLevel) + " under Student t with " +
                              num(m.error_dof) + " dof (3 sigma of a normal)";
            claim.measured = cell(q.v) + " +- " + cell(q.e) + ": difference " + num(c.difference) + " +- " +
                             num(c.combined_error) + " (z = " + num(c.z) + ", p = " + num(c.p_value) + ")";
            claim.passed = c.passed;
            out.claims.push_back(std::move(claim));
        }
        html += "</tr>\n";
    }
    html += "</table>\n";
    out.files.push_back({name + ".csv", csv});
    out.files.push_back({name + ".md", "# " + title + "\n\n" + md});
    out.html = html;
    return out;
}

void add_table_items(std::vector<Item>& items) {
    {
        Item it;
        it.id = "table1";
        it.title = "Table I: temperature ratios, alpha_ij = 0.85, m1 = 3 m2 and 5 m2";
        it.caption =
            "Values of gamma, gamma_x, gamma_r in the middle of the system for N = 500, alpha_ij = 0.85, "
            "eta_{1,0} = eta_{2,0}, m1 = 3 m2 (first three lines), and m1 = 5 m2 (last three lines).";
        Study s;
        s.name = "table1";
        s.preset = "table1_mixture";
        s.vary = {"species[0].mass=3.0,5.0", "restitution.alpha_t=-1.0,-0.5,0.0"};
        s.replicas = 8;  // 7 dof: a replica-spread error estimated from 3 would make z's t tails heavy
        s.quick_replicas = 4;
        it.studies.push_back(s);
        it.build = [](const Inputs& in) {
            const std::vector<PaperRow> paper = {
                {"3", "-1", "0.88", "0.92", ""},      {"3", "-0.5", "0.825", "0.89", "0.83"},
                {"3", "0", "0.79", "0.86", "0.8"},    {"5", "-1", "0.79", "0.845", ""},
                {"5", "-0.5", "0.7", "0.78", "0.69"}, {"5", "0", "0.65", "0.74", "0.66"}};
            ItemOutput out =
                table_output("table1", "Table I", "mass_ratio", paper, measured_rows(study(in, "table1")));
            out.notes =
                "The paper gives no eta0 for its tables; the preset assumes 0.015, the value of Figs. 13, "
                "14 and 17 (gamma depends on it: README, Presets). gamma is T2/T1 of the disks whose "
                "centres lie in 0.4-0.6 L.";
            return out;
        };
        items.push_back(std::move(it));
    }
    {
        Item it;
        it.id = "table2";
        it.title = "Table II: temperature ratios, alpha_ij = 0.9;0.8;0.7 and 0.7;0.8;0.9, m1 = 3 m2";
        it.caption =
            "Values of gamma, gamma_x, gamma_r in the middle of the system for N = 500, alpha_ij = "
            "0.9,0.8,0.7 (first three lines), and alpha_ij = 0.7,0.8,0.9 (last three lines), m1 = 3 m2, "
            "eta_{1,0} = eta_{2,0}.";
        Study s;
        s.name = "table2";
        s.preset = "table2_mixture";
        s.vary = {"restitution.alpha=[[0.9,0.8],[0.8,0.7]],[[0.7,0.8],[0.8,0.9]]",
                  "restitution.alpha_t=-1.0,-0.5,0.0"};
        s.replicas = 8;  // 7 dof: a replica-spread error estimated from 3 would make z's t tails heavy
        s.quick_replicas = 4;
        it.studies.push_back(s);
        it.build = [](const Inputs& in) {
            const std::vector<PaperRow> paper = {{"0.9,0.8,0.7", "-1", "0.735", "0.775", ""},
                                                 {"0.9,0.8,0.7", "-0.5", "0.69", "0.735", "0.735"},
                                                 {"0.9,0.8,0.7", "0", "0.665", "0.72", "0.72"},
                                                 {"0.7,0.8,0.9", "-1", "0.95", "1.0", ""},
                                                 {"0.7,0.8,0.9", "-0.5", "0.89", "0.99", "0.84"},
                                                 {"0.7,0.8,0.9", "0", "0.85", "0.96", "0.81"}};
            ItemOutput out = table_output("table2", "Table II", "alpha_11,alpha_12,alpha_22", paper,
                                          measured_rows(study(in, "table2")));
            out.notes =
                "eta0 = 0.015 is assumed as for Table I (Fig. 17's caption gives it for this mixture).";
            return out;
        };
        items.push_back(std::move(it));
    }
}

}  // namespace vg::app::reproduce
