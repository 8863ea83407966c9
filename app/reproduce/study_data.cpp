#include "app/reproduce/study_data.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace vg::app::reproduce {

namespace fs = std::filesystem;

const StudyData& study(const Inputs& inputs, const std::string& name) {
    const auto it = inputs.find(name);
    if (it == inputs.end()) throw std::runtime_error("the runs of study " + name + " are missing");
    return it->second;
}

const ResultTable* table(const PointData& p, const std::string& file) {
    const auto it = p.tables.find(file);
    return it == p.tables.end() ? nullptr : &it->second;
}

const obs::Column* column(const ResultTable& t, const std::string& name) {
    for (const auto& c : t.columns)
        if (c.name == name) return &c;
    return nullptr;
}

Profile profile(const PointData& p, const std::string& name) {
    Profile out;
    const ResultTable* t = table(p, "profiles.csv");
    if (t == nullptr) return out;
    const obs::Column* c = column(*t, name);
    if (c == nullptr) return out;
    for (double y : t->x) out.y.push_back(y / p.ly);
    out.value = c->value;
    out.error = c->error;
    return out;
}

std::pair<double, double> summary_value(const PointData& p, const std::string& pointer) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    const nlohmann::json::json_pointer ptr(pointer);
    if (!p.summary.contains(ptr)) return {nan, nan};
    const auto& v = p.summary.at(ptr);
    auto number = [&](const char* k) {
        return v.is_object() && v.contains(k) && v.at(k).is_number() ? v.at(k).get<double>() : nan;
    };
    if (v.is_number()) return {v.get<double>(), nan};
    return {number("value"), number("error")};
}

std::string point_value(const PointData& p, const std::string& key) {
    for (const auto& [k, v] : p.values)
        if (k == key) return v;
    return "";
}

double table_stat(const ResultTable& t, const std::string& name) {
    const std::string prefix = name + " = ";
    for (const std::string& c : t.comments) {
        if (c.rfind(prefix, 0) != 0) continue;
        try {
            return std::stod(c.substr(prefix.size()));
        } catch (const std::exception&) {
            break;
        }
    }
    return std::numeric_limits<double>::quiet_NaN();
}

namespace {
nlohmann::json read_json(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    try {
        return nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        throw std::runtime_error(path.string() + ": " + e.what());
    }
}
}  // namespace

PointData read_point(const fs::path& dir) {
    PointData p;
    p.summary = read_json(dir / "summary.json");
    const nlohmann::json run = read_json(dir / "run.json");
    p.ly = run.at("resolved").at("ly").get<double>();
    p.eta0 = run.at("resolved").value("eta0", 0.0);
    const int blocks = run.contains("averaging") ? run["averaging"].value("blocks", 10) : 10;
    p.error_dof = std::max(1, blocks - 1);
    p.tables["profiles.csv"] = read_result_table(dir / "profiles.csv");
    if (fs::is_directory(dir / "distributions")) {
        for (const auto& e : fs::directory_iterator(dir / "distributions")) {
            if (e.path().extension() != ".csv") continue;
            p.tables["distributions/" + e.path().filename().string()] = read_result_table(e.path());
        }
    }
    return p;
}

}  // namespace vg::app::reproduce
