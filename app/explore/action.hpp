#pragma once
// Action: everything a person, a script line or (later) the HTTP API can ask of the explorer, as one
// closed set of verbs. The panel's widgets produce Actions, and so do script lines (parse_action),
// so a script runs exactly the code a click runs. The Explorer (explorer.hpp) carries them out.
//
// Script syntax, one action per line (`#` starts a comment):
//   size WxH | set KEY VALUE | restart | run T | pause | play | step [collision|event|T]
//   speed X|max | color MODE | colormap NAME|auto | color-species NAME|NUMBER|auto
//   arrows on|off | zoom F [X Y] | pan DX DY
//   view reset | trail K | plot NAME on|off | reset-averages | panel
//   open|closed click X Y | click-pixel X Y | key NAME | select I | screenshot NAME | record start FILE
//   record stop | save-runfile FILE | compare KEY VALUE | compare off | expect KEY OP VALUE

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

namespace vg::app::explore {

namespace act {
struct Size {
    int width = 1280, height = 720;
};
struct Set {  // a run-file key, e.g. restitution.alpha = 0.7 (live when the engine can apply it)
    std::string key, value;
};
struct Restart {};
struct Run {  // advance this much simulated time (script mode: in lockstep, drawing UI frames)
    double time = 0.0;
};
struct Pause {};
struct Play {};
enum class StepKind { Collision, Event, Time };
struct Step {
    StepKind kind = StepKind::Collision;
    double time = 0.0;  // for StepKind::Time
};
struct Speed {  // simulated time per second of wall time; 0 = as fast as it goes
    double per_second = 0.0;
};
struct Color {
    std::string mode;
};
struct Arrows {
    bool on = false;
};
struct Colormap {  // the colourmap of the continuous colour modes; "auto" = each mode's own
    std::string name;
};
struct ColorSpecies {  // the species `color species-temperature` colours: name, number from 1, or auto
    std::string name;  // "auto" = the lightest
};
struct Zoom {  // the box drawn `factor` times larger (1 = whole box, up to 64), centred on (x, y)
    double factor = 1.0;
    std::optional<double> x, y;  // box coordinates (sigma); unset = the view's centre stays
};
struct Pan {  // the view's centre moves by (dx, dy) sigma
    double dx = 0.0, dy = 0.0;
};
struct ViewReset {};  // the whole box again
struct Trail {        // trails over this many past frames, 0..64 (0 = none)
    int frames = 0;
};
struct Plot {
    std::string name;
    bool on = true;
};
struct ResetAverages {};
struct Panel {
    bool open = true;
};
struct Click {  // box coordinates, units of sigma
    double x = 0.0, y = 0.0;
};
struct ClickPixel {  // frame pixel, from the top-left corner
    int x = 0, y = 0;
};
struct Key {
    std::string name;
};
struct Select {  // a disk by index; nothing = deselect
    std::optional<std::uint32_t> disk;
};
struct Screenshot {
    std::string name;
};
struct RecordStart {
    std::string file;
};
struct RecordStop {};
struct SaveRunfile {
    std::string file;
};
struct Compare {  // a second world with key = value beside the first; key "off" (no value): stop
    std::string key, value;
};
enum class Op { Less, LessEq, Greater, GreaterEq, Equal, NotEqual };
struct Expect {
    std::string key;
    Op op = Op::Equal;
    std::string value;
};
}  // namespace act

using Action = std::variant<act::Size, act::Set, act::Restart, act::Run, act::Pause, act::Play, act::Step,
                            act::Speed, act::Color, act::Colormap, act::ColorSpecies, act::Arrows, act::Zoom,
                            act::Pan, act::ViewReset, act::Trail, act::Plot, act::ResetAverages, act::Panel,
                            act::Click, act::ClickPixel, act::Key, act::Select, act::Screenshot,
                            act::RecordStart, act::RecordStop, act::SaveRunfile, act::Compare, act::Expect>;

// A line that is not an action: what is wrong, in one line.
struct ActionError {
    std::string message;
};

// Parses one script line (comments and blank lines give nothing). Throws ActionError.
std::optional<Action> parse_action(const std::string& line);

// The line that parse_action reads back into this action (for logs and the HTTP API).
std::string to_line(const Action& a);

// The verbs, for --help and error messages.
inline constexpr const char* kVerbs =
    "size, set, restart, run, pause, play, step, speed, color, colormap, color-species, arrows, zoom, pan, "
    "view, trail, "
    "plot, "
    "reset-averages, panel, click, click-pixel, key, select, screenshot, record, save-runfile, compare, "
    "expect";

}  // namespace vg::app::explore
