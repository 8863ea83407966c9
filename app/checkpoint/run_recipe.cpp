#include "app/checkpoint/run_recipe.hpp"

#include <fstream>
#include <sstream>

#include "app/cli_errors.hpp"
#include "app/preset_search.hpp"

namespace vg::app {

RunRecipe make_recipe(const RunOptions& options) {
    RunRecipe r{options};
    r.options.stop_at.reset();
    if (r.options.run_file_text) return r;
    load_with_flags(options);  // every message about the file and the flags, as `run` gives them
    const std::string path = find_run_file(options.run_file);
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) throw UsageError(path + ": cannot read the run file");
    r.options.run_file = path;
    r.options.run_file_text = text.str();
    return r;
}

RunFile load_recipe(const RunRecipe& recipe) {
    return load_with_flags(recipe.options);
}

}  // namespace vg::app
