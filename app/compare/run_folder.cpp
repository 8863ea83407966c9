#include "app/compare/run_folder.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "app/cli_errors.hpp"

namespace vg::app::compare {
namespace fs = std::filesystem;
namespace {

std::string slurp(const fs::path& p, const fs::path& run) {
    std::ifstream in(p, std::ios::binary);
    if (!in)
        throw UsageError(run.string() + " is not a complete run folder: " + p.filename().string() +
                         " is missing");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

bool parse_number(std::string s, double& out) {
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
    if (s == "nan" || s == "-nan") {
        out = std::nan("");
        return true;
    }
    try {
        std::size_t used = 0;
        out = std::stod(s, &used);
        return used == s.size();
    } catch (const std::exception&) {
        return false;
    }
}

void collect(const nlohmann::json& j, const std::string& prefix, std::vector<Scalar>& out) {
    if (!j.is_object()) return;
    auto number = [](const nlohmann::json& v) { return v.is_number(); };
    if (j.contains("value") && j.contains("error") && number(j["value"]) && number(j["error"])) {
        out.push_back({prefix, j["value"].get<double>(), j["error"].get<double>()});
        return;
    }
    for (const auto& [key, v] : j.items()) {
        const std::string path = prefix.empty() ? key : prefix + "." + key;
        const std::string err_key = key + "_error";
        if (number(v) && j.contains(err_key) && number(j[err_key])) {
            out.push_back({path, v.get<double>(), j[err_key].get<double>()});
        } else if (v.is_object()) {
            collect(v, path, out);
        }
    }
}

}  // namespace

Table parse_table(const std::string& text, const std::string& file, const std::string& where) {
    Table t;
    t.file = file;
    std::istringstream in(text);
    std::string line;
    std::vector<std::string> header;
    std::vector<std::vector<double>> cells;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        const std::vector<std::string> parts = split(line);
        if (header.empty()) {
            header = parts;
            cells.resize(header.size());
            continue;
        }
        if (parts.size() != header.size()) {
            throw UsageError(where + " line " + std::to_string(line_no) + " has " +
                             std::to_string(parts.size()) + " fields, the header " +
                             std::to_string(header.size()) + " (a damaged file: run again)");
        }
        for (std::size_t k = 0; k < parts.size(); ++k) {
            double v = 0;
            if (!parse_number(parts[k], v))
                throw UsageError(where + " line " + std::to_string(line_no) + ": '" + parts[k] +
                                 "' is not a number (a damaged file: run again)");
            cells[k].push_back(v);
        }
    }
    if (header.empty()) throw UsageError(where + " has no header row (a damaged file: run again)");
    t.x_name = header[0];
    t.x = cells[0];
    for (std::size_t k = 1; k < header.size(); ++k) {
        const auto err = std::find(header.begin(), header.end(), header[k] + "_err");
        if (err == header.end()) continue;
        t.columns.push_back({header[k], cells[k], cells[static_cast<std::size_t>(err - header.begin())]});
    }
    return t;
}

std::vector<Scalar> summary_scalars(const nlohmann::json& summary) {
    std::vector<Scalar> out;
    collect(summary, "", out);
    return out;
}

bool is_run_folder(const fs::path& path) {
    std::error_code ec;
    return fs::is_directory(path, ec) && fs::is_regular_file(path / "run.json", ec);
}

RunFolder read_run_folder(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_directory(path, ec))
        throw UsageError(path.string() +
                         " is neither a run folder nor a PNG image (give two run folders or two PNGs)");
    if (!fs::is_regular_file(path / "run.json", ec))
        throw UsageError(path.string() +
                         " is not a run folder: it has no run.json (give folders `vibrogas run` wrote)");
    RunFolder r;
    r.path = path;
    auto json_of = [&](const char* name) {
        try {
            return nlohmann::json::parse(slurp(path / name, path));
        } catch (const nlohmann::json::parse_error& e) {
            throw UsageError((path / name).string() + " is not valid JSON (a damaged file: run again): " +
                             std::string(e.what()).substr(0, 120));
        }
    };
    const nlohmann::json manifest = json_of("run.json");
    if (!manifest.contains("parameters") || !manifest["parameters"].is_object())
        throw UsageError((path / "run.json").string() +
                         " has no \"parameters\": not a run manifest of vibrogas");
    r.parameters = manifest["parameters"];
    const auto& averaging = manifest.value("averaging", nlohmann::json::object());
    r.blocks = averaging.contains("blocks") && averaging["blocks"].is_number_integer()
                   ? averaging["blocks"].get<int>()
                   : 0;
    r.tables.push_back(
        parse_table(slurp(path / "profiles.csv", path), "profiles.csv", (path / "profiles.csv").string()));
    std::vector<fs::path> distributions;
    if (fs::is_directory(path / "distributions", ec)) {
        for (const auto& entry : fs::directory_iterator(path / "distributions"))
            if (entry.path().extension() == ".csv") distributions.push_back(entry.path());
    }
    std::sort(distributions.begin(), distributions.end());
    for (const fs::path& p : distributions)
        r.tables.push_back(parse_table(slurp(p, path), "distributions/" + p.filename().string(), p.string()));
    r.scalars = summary_scalars(json_of("summary.json"));
    return r;
}

}  // namespace vg::app::compare
