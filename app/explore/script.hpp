#pragma once
// Script mode: a plain-text file of actions (one a line, `#` comments; action.hpp lists the
// verbs) replayed against an Explorer in lockstep. Every line is parsed before the first runs, so
// a typo on line 40 does not cost the 39 before it. A line that cannot be parsed or run stops the
// script naming FILE:LINE (exit 2); a failed `expect` stops it the same way with exit 1.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/explore/action.hpp"

namespace vg::app::explore {

class Explorer;

struct ScriptLine {
    int number = 0;  // 1-based line in the file
    Action action;
};

// Reads and parses a script. Throws UsageError "FILE:LINE: message" for a bad line or unreadable file.
std::vector<ScriptLine> read_script(const std::string& path);

// Runs the lines in order; returns the exit status (0, 1 for a failed expect, 2 for a line that
// could not run), printing one line on `err` for a failure. `after` (if any) is called after each
// line has run, e.g. for the window to save what it shows after a screenshot.
int run_script(Explorer& explorer, const std::string& path, const std::vector<ScriptLine>& lines,
               std::ostream& err, const std::function<void(const Action&)>& after = {});

}  // namespace vg::app::explore
