#include "app/explore/script.hpp"

#include <fstream>
#include <ostream>

#include "app/cli_errors.hpp"
#include "app/explore/explorer.hpp"
#include "render/output/movie_sink.hpp"

namespace vg::app::explore {

std::vector<ScriptLine> read_script(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw UsageError("--script " + path + ": cannot read the file");
    std::vector<ScriptLine> lines;
    std::string text;
    for (int n = 1; std::getline(in, text); ++n) {
        try {
            if (auto a = parse_action(text)) lines.push_back({n, std::move(*a)});
        } catch (const ActionError& e) {
            throw UsageError(path + ":" + std::to_string(n) + ": " + e.message);
        }
    }
    return lines;
}

int run_script(Explorer& explorer, const std::string& path, const std::vector<ScriptLine>& lines,
               std::ostream& err, const std::function<void(const Action&)>& after) {
    for (const ScriptLine& line : lines) {
        const std::string where = path + ":" + std::to_string(line.number) + ": ";
        try {
            explorer.apply(line.action);
            if (after) after(line.action);
        } catch (const ActionError& e) {
            print_error(where + e.message, err);
            return kExitBadInput;
        } catch (const ExpectFailed& e) {
            print_error(where + e.message, err);
            return kExitRunFailed;
        } catch (const UsageError& e) {
            print_error(where + e.what(), err);
            return kExitBadInput;
        } catch (const std::exception& e) {
            // The engine failed (an inelastic collapse, say) or a file could not be written.
            print_error(where + to_line(line.action) + ": " + e.what(), err);
            return kExitRunFailed;
        }
    }
    return kExitOk;
}

}  // namespace vg::app::explore
