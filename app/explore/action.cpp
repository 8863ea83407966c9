#include "app/explore/action.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

namespace vg::app::explore {
namespace {

std::vector<std::string> words(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

[[noreturn]] void fail(const std::string& message) {
    throw ActionError{message};
}

void need(const std::vector<std::string>& w, std::size_t n, const char* usage) {
    if (w.size() != n) fail(std::string("'") + w[0] + "' takes " + usage);
}

double number(const std::string& text, const std::string& what) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        fail(what + " must be a number, got '" + text + "'");
    return v;
}

int integer(const std::string& text, const std::string& what) {
    int v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size())
        fail(what + " must be a whole number, got '" + text + "'");
    return v;
}

bool on_off(const std::string& text, const std::string& what) {
    if (text == "on") return true;
    if (text == "off") return false;
    fail(what + " must be on or off, got '" + text + "'");
}

const char* op_text(act::Op op) {
    switch (op) {
        case act::Op::Less:
            return "<";
        case act::Op::LessEq:
            return "<=";
        case act::Op::Greater:
            return ">";
        case act::Op::GreaterEq:
            return ">=";
        case act::Op::Equal:
            return "==";
        case act::Op::NotEqual:
            return "!=";
    }
    return "==";
}

}  // namespace

std::optional<Action> parse_action(const std::string& raw) {
    const std::string line = raw.substr(0, raw.find('#'));
    const auto w = words(line);
    if (w.empty()) return std::nullopt;
    const std::string& verb = w[0];
    if (verb == "size") {
        need(w, 2, "WIDTHxHEIGHT, e.g. size 1280x720");
        const auto x = w[1].find('x');
        if (x == std::string::npos) fail("size must be WIDTHxHEIGHT, e.g. 1280x720, got '" + w[1] + "'");
        return act::Size{integer(w[1].substr(0, x), "the width"), integer(w[1].substr(x + 1), "the height")};
    }
    if (verb == "set") {
        need(w, 3, "a run-file key and a value, e.g. set restitution.alpha 0.7");
        return act::Set{w[1], w[2]};
    }
    if (verb == "restart") {
        need(w, 1, "no argument");
        return act::Restart{};
    }
    if (verb == "run") {
        need(w, 2, "a simulated time, e.g. run 10");
        const double t = number(w[1], "the time of 'run'");
        if (!(t > 0)) fail("the time of 'run' must be > 0, got " + w[1]);
        return act::Run{t};
    }
    if (verb == "pause") {
        need(w, 1, "no argument");
        return act::Pause{};
    }
    if (verb == "play") {
        need(w, 1, "no argument");
        return act::Play{};
    }
    if (verb == "step") {
        if (w.size() == 1 || (w.size() == 2 && w[1] == "collision")) return act::Step{};
        if (w.size() == 2 && w[1] == "event") return act::Step{act::StepKind::Event, 0.0};
        need(w, 2, "collision, event or a simulated time, e.g. step 0.5");
        const double t = number(w[1], "the time of 'step'");
        if (!(t > 0)) fail("the time of 'step' must be > 0, got " + w[1]);
        return act::Step{act::StepKind::Time, t};
    }
    if (verb == "speed") {
        need(w, 2, "simulated time per second of wall time, or max");
        if (w[1] == "max") return act::Speed{0.0};
        const double v = number(w[1], "the speed");
        if (!(v > 0)) fail("the speed must be > 0 (or max), got " + w[1]);
        return act::Speed{v};
    }
    if (verb == "color" || verb == "colour") {
        need(w, 2, "a colour mode: species, temperature, speed, vx, spin or species-temperature");
        return act::Color{w[1]};
    }
    if (verb == "colormap" || verb == "colourmap") {
        need(w, 2, "a colourmap: viridis, magma, coolwarm, or auto (each colour mode's own)");
        return act::Colormap{w[1]};
    }
    if (verb == "color-species" || verb == "colour-species") {
        need(w, 2,
             "the species species-temperature colours: its name, its number from 1, or auto (the lightest)");
        return act::ColorSpecies{w[1]};
    }
    if (verb == "zoom") {
        if (w.size() != 2 && w.size() != 4)
            fail(
                "'zoom' takes a factor 1..64 (1 = the whole box) and optionally the centre X Y, e.g. zoom 4 "
                "20 30");
        const double f = number(w[1], "the zoom factor");
        if (!(f >= 1.0 && f <= 64.0)) fail("the zoom factor must be 1..64 (1 = the whole box), got " + w[1]);
        act::Zoom z{f, std::nullopt, std::nullopt};
        if (w.size() == 4) {
            z.x = number(w[2], "the zoom centre's x");
            z.y = number(w[3], "the zoom centre's y");
        }
        return z;
    }
    if (verb == "pan") {
        need(w, 3, "DX DY, the view's move in units of sigma, e.g. pan 5 -2");
        return act::Pan{number(w[1], "pan's DX"), number(w[2], "pan's DY")};
    }
    if (verb == "view") {
        need(w, 2, "reset");
        if (w[1] != "reset") fail("'view' takes reset, got '" + w[1] + "'");
        return act::ViewReset{};
    }
    if (verb == "arrows") {
        need(w, 2, "on or off");
        return act::Arrows{on_off(w[1], "arrows")};
    }
    if (verb == "trail") {
        need(w, 2, "a number of past frames 0..64 (0 = no trails)");
        const int k = integer(w[1], "the trail length");
        if (k < 0 || k > 64) fail("the trail length must be 0..64 frames, got " + w[1]);
        return act::Trail{k};
    }
    if (verb == "plot") {
        need(w, 3, "a plot name and on|off, e.g. plot T off");
        return act::Plot{w[1], on_off(w[2], "plot " + w[1])};
    }
    if (verb == "reset-averages") {
        need(w, 1, "no argument");
        return act::ResetAverages{};
    }
    if (verb == "panel") {
        need(w, 2, "open or closed");
        if (w[1] != "open" && w[1] != "closed") fail("panel must be open or closed, got '" + w[1] + "'");
        return act::Panel{w[1] == "open"};
    }
    if (verb == "click") {
        need(w, 3, "box coordinates X Y in units of sigma");
        return act::Click{number(w[1], "x"), number(w[2], "y")};
    }
    if (verb == "click-pixel") {
        need(w, 3, "pixel coordinates X Y from the top-left corner");
        return act::ClickPixel{integer(w[1], "x"), integer(w[2], "y")};
    }
    if (verb == "key") {
        need(w, 2, "a key name, e.g. key space");
        return act::Key{w[1]};
    }
    if (verb == "select") {
        need(w, 2, "a disk index or none");
        if (w[1] == "none") return act::Select{};
        const int i = integer(w[1], "the disk index");
        if (i < 0) fail("the disk index must be >= 0");
        return act::Select{static_cast<std::uint32_t>(i)};
    }
    if (verb == "screenshot") {
        need(w, 2, "a name (writes OUT/NAME.png)");
        if (w[1].find('/') != std::string::npos || w[1] == "." || w[1] == "..")
            fail("a screenshot name is a file name in the output folder, without '/'");
        // NAME.png names the same file as NAME (OUT/NAME.png, and OUT/NAME.window.png), not NAME.png.png.
        std::string name = w[1];
        if (name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0) name.resize(name.size() - 4);
        return act::Screenshot{name};
    }
    if (verb == "record") {
        if (w.size() == 2 && w[1] == "stop") return act::RecordStop{};
        if (w.size() == 3 && w[1] == "start") return act::RecordStart{w[2]};
        fail("'record' takes start FILE or stop");
    }
    if (verb == "save-runfile") {
        need(w, 2, "a file name (.toml)");
        return act::SaveRunfile{w[1]};
    }
    if (verb == "compare") {
        if (w.size() == 2 && w[1] == "off") return act::Compare{"off", ""};
        need(w, 3, "a run-file key and the other world's value, e.g. compare restitution.alpha 0.7, or off");
        return act::Compare{w[1], w[2]};
    }
    if (verb == "expect") {
        need(w, 4, "KEY OP VALUE, e.g. expect time > 100");
        static const std::pair<const char*, act::Op> ops[] = {
            {"<", act::Op::Less},       {"<=", act::Op::LessEq}, {">", act::Op::Greater},
            {">=", act::Op::GreaterEq}, {"==", act::Op::Equal},  {"!=", act::Op::NotEqual}};
        for (const auto& [text, op] : ops)
            if (w[2] == text) return act::Expect{w[1], op, w[3]};
        fail("the operator of 'expect' must be one of < <= > >= == !=, got '" + w[2] + "'");
    }
    fail("unknown verb '" + verb + "' (the verbs: " + kVerbs + ")");
}

std::string to_line(const Action& a) {
    std::ostringstream o;
    o.precision(12);
    std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, act::Size>) o << "size " << x.width << 'x' << x.height;
            if constexpr (std::is_same_v<T, act::Set>) o << "set " << x.key << ' ' << x.value;
            if constexpr (std::is_same_v<T, act::Restart>) o << "restart";
            if constexpr (std::is_same_v<T, act::Run>) o << "run " << x.time;
            if constexpr (std::is_same_v<T, act::Pause>) o << "pause";
            if constexpr (std::is_same_v<T, act::Play>) o << "play";
            if constexpr (std::is_same_v<T, act::Step>) {
                o << "step ";
                if (x.kind == act::StepKind::Collision) o << "collision";
                if (x.kind == act::StepKind::Event) o << "event";
                if (x.kind == act::StepKind::Time) o << x.time;
            }
            if constexpr (std::is_same_v<T, act::Speed>) {
                o << "speed ";
                if (x.per_second > 0)
                    o << x.per_second;
                else
                    o << "max";
            }
            if constexpr (std::is_same_v<T, act::Color>) o << "color " << x.mode;
            if constexpr (std::is_same_v<T, act::Colormap>) o << "colormap " << x.name;
            if constexpr (std::is_same_v<T, act::ColorSpecies>) o << "color-species " << x.name;
            if constexpr (std::is_same_v<T, act::Zoom>) {
                o << "zoom " << x.factor;
                if (x.x && x.y) o << ' ' << *x.x << ' ' << *x.y;
            }
            if constexpr (std::is_same_v<T, act::Pan>) o << "pan " << x.dx << ' ' << x.dy;
            if constexpr (std::is_same_v<T, act::ViewReset>) o << "view reset";
            if constexpr (std::is_same_v<T, act::Arrows>) o << "arrows " << (x.on ? "on" : "off");
            if constexpr (std::is_same_v<T, act::Trail>) o << "trail " << x.frames;
            if constexpr (std::is_same_v<T, act::Plot>)
                o << "plot " << x.name << ' ' << (x.on ? "on" : "off");
            if constexpr (std::is_same_v<T, act::ResetAverages>) o << "reset-averages";
            if constexpr (std::is_same_v<T, act::Panel>) o << "panel " << (x.open ? "open" : "closed");
            if constexpr (std::is_same_v<T, act::Click>) o << "click " << x.x << ' ' << x.y;
            if constexpr (std::is_same_v<T, act::ClickPixel>) o << "click-pixel " << x.x << ' ' << x.y;
            if constexpr (std::is_same_v<T, act::Key>) o << "key " << x.name;
            if constexpr (std::is_same_v<T, act::Select>) {
                o << "select ";
                if (x.disk)
                    o << *x.disk;
                else
                    o << "none";
            }
            if constexpr (std::is_same_v<T, act::Screenshot>) o << "screenshot " << x.name;
            if constexpr (std::is_same_v<T, act::RecordStart>) o << "record start " << x.file;
            if constexpr (std::is_same_v<T, act::RecordStop>) o << "record stop";
            if constexpr (std::is_same_v<T, act::SaveRunfile>) o << "save-runfile " << x.file;
            if constexpr (std::is_same_v<T, act::Compare>)
                o << "compare " << x.key << (x.value.empty() ? "" : " ") << x.value;
            if constexpr (std::is_same_v<T, act::Expect>)
                o << "expect " << x.key << ' ' << op_text(x.op) << ' ' << x.value;
        },
        a);
    return o.str();
}

}  // namespace vg::app::explore
