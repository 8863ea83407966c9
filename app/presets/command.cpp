// `vibrogas presets`: the presets `run`, `render` and `sweep` find by name, with their descriptions
// and the folders searched (app/preset_search.hpp).
#include <algorithm>
#include <iostream>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/preset_search.hpp"

namespace vg::app {

void add_presets_command(CLI::App& cli, int& exit_code) {
    CLI::App* sub = cli.add_subcommand(
        "presets", "List the presets (run files found by name: vibrogas run NAME) with their descriptions");
    sub->callback([&exit_code] {
        const auto presets = list_presets();
        std::size_t width = 0;
        for (const auto& p : presets) width = std::max(width, p.name.size());
        for (const auto& p : presets)
            std::cout << p.name << std::string(width + 2 - p.name.size(), ' ') << p.description << '\n';
        std::cerr << "(searched:";
        for (const auto& d : preset_folders()) std::cerr << ' ' << d.string();
        std::cerr << ")\n";
        if (presets.empty()) {
            print_error(
                "no presets found: install with `cmake --install`, or set VIBROGAS_PRESETS to a folder");
            exit_code = kExitBadInput;
            return;
        }
        exit_code = kExitOk;
    });
}

}  // namespace vg::app
