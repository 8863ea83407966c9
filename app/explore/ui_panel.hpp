#pragma once
// The explorer's user interface, drawn with Dear ImGui inside the renderer's frame: the control
// panel on the right (collapsible), the disk inspector in it, the highlight of the selected disk,
// disk picking with the mouse and the keyboard shortcuts. It draws from the ExplorerState and only
// returns Actions; it changes nothing itself, so a script's actions and a person's clicks take
// the same road (Explorer::apply).

#include <vector>

#include "app/explore/action.hpp"
#include "app/explore/explorer_state.hpp"
#include "render/draw/layout.hpp"

namespace vg::app::explore {

// The panel's width in a frame `frame_width` wide (open), in pixels.
int panel_width(int frame_width);

// Key indices of io.KeysDown for the key names of `key NAME` (letters a-z, digits, space, escape,
// enter, tab, backspace, left, right, up, down); -1 for an unknown name. The same indices are set
// in io.KeyMap, so ImGui's own keyboard handling sees them too.
int key_index(const std::string& name);
void set_key_map(int* key_map);  // io.KeyMap

// The keyboard shortcuts, for --help.
inline constexpr const char* kShortcuts =
    "space play/pause, s step one collision, r reset averages, p panel open/closed, c next colour mode, "
    "a arrows on/off, escape deselect, v reset the view (zoom and pan)";

// Draws the UI of one frame (inside the ImGui frame) and appends what the person asked for. `box`
// is the box's frame in the picture, `view` how box points map to pixels (they differ when zoomed).
void draw_ui(const ExplorerState& state, const render::BoxLayout& box, const render::BoxLayout& view,
             std::vector<Action>& out);

}  // namespace vg::app::explore
