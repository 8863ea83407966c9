#include "app/explore/runfile_writer.hpp"

#include <sstream>

#include <toml++/toml.h>

#include "app/cli_errors.hpp"
#include "app/run_file/parts.hpp"

namespace vg::app::explore {

std::string runfile_text(const std::string& original_path, const std::vector<std::string>& overrides,
                         const std::vector<ParameterChange>& log, double time_now) {
    toml::table root;
    try {
        root = toml::parse_file(original_path);
    } catch (const toml::parse_error& e) {
        throw UsageError(original_path + ": " + std::string(e.description()));
    }
    for (const std::string& o : overrides) reading::apply_override(root, o, "");
    std::ostringstream out;
    out << "# Saved by `vibrogas explore` at t = " << time_now << " from " << original_path << ".\n";
    out << "# Changes made in the explorer (key = value at simulated time t):\n";
    if (log.empty()) out << "#   none\n";
    for (const ParameterChange& c : log) out << "#   t = " << c.time << ": " << c.change << "\n";
    out << "# The values below are those in force at the end: a run of this file starts from them.\n\n";
    out << toml::toml_formatter(root) << "\n";
    return out.str();
}

}  // namespace vg::app::explore
