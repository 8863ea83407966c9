#pragma once
// How a run's run file was made (the run file's text, the flags, the --set overrides), stored in
// each checkpoint so `vibrogas resume DIR` rebuilds exactly the same RunFile even if the file has
// since changed or moved (the parameters' hash in the checkpoint then confirms it).

#include <string>

#include "app/run/flags.hpp"
#include "app/run_file/run_file.hpp"
#include "engine/state_bytes.hpp"

namespace vg::app {

struct RunRecipe {
    RunOptions options;  // run_file: the path the text was read from; run_file_text: the text
};

// The recipe of `options`: reads the run file (a path or a preset's name) as load_with_flags does.
RunRecipe make_recipe(const RunOptions& options);

// The run file the recipe gives (load_with_flags on the stored text).
RunFile load_recipe(const RunRecipe& recipe);

void save_recipe(ByteWriter& out, const RunRecipe& recipe);
RunRecipe load_recipe_bytes(ByteReader& in);  // StateError if malformed

}  // namespace vg::app
