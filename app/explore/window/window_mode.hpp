#pragma once
// Window mode: the explorer in a GLFW window. The renderer draws each UI frame into its own
// framebuffer as in every other mode; the window's back buffer receives a copy of that picture
// (Explorer::present) and is swapped, and the window's mouse and keys go to ImGui as the explorer's
// input events. With a script, the script drives the UI in lockstep as in script mode and the
// window shows its frames (and closes when the script ends); without one the engine runs in its
// own thread until the window is closed, or on Ctrl-C / SIGTERM.

#include <iosfwd>
#include <string>
#include <vector>

#include "app/explore/explorer.hpp"
#include "app/explore/script.hpp"

namespace vg::app::explore {

struct WindowOptions {
    std::string script;             // empty: interactive
    std::vector<ScriptLine> lines;  // the script, parsed
    // After each `screenshot NAME`, also write OUT/NAME.window.png: the window's back buffer as
    // it was shown (the tests compare it with script mode's frame).
    bool capture = false;
    double fps = 60.0;  // interactive: the most UI frames per second
};

// Opens the window (throws UsageError when none can open, saying why), then runs. Returns the exit
// status (as run_script does with a script; 0 when the window is closed, 128 + signal on a signal).
int run_window(ExplorerOptions explorer_options, const WindowOptions& options, std::ostream& out,
               std::ostream& err);

}  // namespace vg::app::explore
