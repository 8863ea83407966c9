#include "app/explore/ui_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "app/number_format.hpp"
#include "app/run_file/run_file.hpp"
#include "engine/wall_kind_names.hpp"

namespace vg::app::explore {
namespace {

constexpr int kKeyEscape = 256, kKeyEnter = 257, kKeyTab = 258, kKeyBackspace = 259, kKeyLeft = 260,
              kKeyRight = 261, kKeyUp = 262, kKeyDown = 263;

std::string number_text(double v) {
    return significant(v, 4);
}

const char* const kWallChoices[] = {"elastic", "sawtooth", "thermal"};

int wall_choice(WallKind k) {
    switch (k) {
        case WallKind::Elastic:
            return 0;
        case WallKind::Sawtooth:
            return 1;
        case WallKind::Thermal:
            return 2;
        default:
            return -1;
    }
}

// A slider for a live number: emits `set KEY VALUE` when moved. Ctrl+click makes it a text field
// (ImGui's); a typed number is applied once, when the field is left with Enter or a click
// elsewhere, not at every key (typing 0.55 would set 0 and 0.5 first); Escape drops it.
void number_slider(const char* label, const std::string& key, double value, float lo, float hi,
                   std::vector<Action>& out, bool log_scale = false) {
    auto v = static_cast<float>(value);
    const bool changed =
        ImGui::SliderFloat(label, &v, lo, hi, "%.3f", log_scale ? ImGuiSliderFlags_Logarithmic : 0);
    const bool typing = ImGui::IsItemActive() && ImGui::GetIO().WantTextInput;
    ImGuiStorage* store = ImGui::GetStateStorage();
    const ImGuiID typed = ImGui::GetID((key + " typed").c_str()),
                  has_typed = ImGui::GetID((key + " has typed").c_str());
    if (changed && typing) {
        store->SetFloat(typed, v);
        store->SetBool(has_typed, true);
    } else if (changed) {
        out.push_back(act::Set{key, number_text(v)});
    }
    if (ImGui::IsItemDeactivated() && store->GetBool(has_typed)) {
        if (!ImGui::IsKeyPressed(kKeyEscape, false))
            out.push_back(act::Set{key, number_text(store->GetFloat(typed))});
        store->SetBool(has_typed, false);
    }
}

void wall_controls(const char* side, const WallDef& w, std::vector<Action>& out) {
    const std::string prefix = std::string("walls.") + side + ".";
    const int choice = wall_choice(w.kind);
    ImGui::PushID(side);
    if (choice < 0) {
        ImGui::TextWrapped("%s wall: %s (restart to change)", side, name_of(kWallKindNames, w.kind));
    } else {
        int c = choice;
        if (ImGui::Combo((std::string(side) + " wall").c_str(), &c, kWallChoices, 3) && c != choice)
            out.push_back(act::Set{prefix + "kind", kWallChoices[c]});
        if (w.kind == WallKind::Sawtooth)
            number_slider("v0", prefix + "velocity", w.velocity, 0.1f, 5.0f, out);
        if (w.kind == WallKind::Thermal)
            number_slider("T0", prefix + "temperature", w.temperature, 0.1f, 5.0f, out);
    }
    ImGui::PopID();
}

void physics_section(const ExplorerState& s, std::vector<Action>& out) {
    const WorldDef& d = s.frame.definition;
    const std::size_t ns = d.species.size();
    if (ns == 1 && d.alpha.size() == 1) {
        number_slider("alpha", "restitution.alpha", d.alpha[0], 0.0f, 1.0f, out);
        number_slider("alpha_t", "restitution.alpha_t", d.alpha_t[0], -1.0f, 1.0f, out);
    } else {
        // One slider per pair; the matrix stays symmetric.
        for (std::size_t a = 0; a < ns; ++a)
            for (std::size_t b = a; b < ns; ++b) {
                const std::string label = "alpha_" + std::to_string(a + 1) + std::to_string(b + 1);
                auto v = static_cast<float>(d.alpha[a * ns + b]);
                if (ImGui::SliderFloat(label.c_str(), &v, 0.0f, 1.0f, "%.3f")) {
                    std::ostringstream m;
                    m << '[';
                    for (std::size_t i = 0; i < ns; ++i) {
                        m << (i ? ",[" : "[");
                        for (std::size_t j = 0; j < ns; ++j) {
                            const bool pair = (i == a && j == b) || (i == b && j == a);
                            m << (j ? "," : "") << number_text(pair ? v : d.alpha[i * ns + j]);
                        }
                        m << ']';
                    }
                    m << ']';
                    out.push_back(act::Set{"restitution.alpha", m.str()});
                }
            }
    }
    if (d.bottom.kind != WallKind::Periodic) {
        number_slider("gravity", "gravity", d.gravity, 0.0f, 2.0f, out);
        wall_controls("bottom", d.bottom, out);
        wall_controls("top", d.top, out);
    } else {
        ImGui::TextUnformatted("walls: periodic in y");
    }
    bool driven = d.driving.kind != Driving::None;
    if (ImGui::Checkbox("white-noise driving", &driven))
        out.push_back(act::Set{"driving.kind", driven ? "white_noise" : "none"});
    if (driven) number_slider("xi0^2", "driving.strength", d.driving.strength, 0.001f, 10.0f, out, true);
}

void view_section(const ExplorerState& s, std::vector<Action>& out) {
    // In ColourMode order; species-temperature colours the lightest species (the others as outlines).
    static const char* const modes[] = {"species", "temperature", "speed",
                                        "vx",      "spin",        "species-temperature"};
    int mode = static_cast<int>(s.color);
    if (ImGui::Combo("colour", &mode, modes, 6) && mode != static_cast<int>(s.color))
        out.push_back(act::Color{modes[mode]});
    static const char* const maps[] = {"auto", "viridis", "magma", "coolwarm"};
    int map = 0;
    for (int k = 1; k < 4; ++k)
        if (s.colourmap && render::colourmap_name(*s.colourmap) == maps[k]) map = k;
    const int was = map;
    if (s.color != render::ColourMode::Species && ImGui::Combo("colormap", &map, maps, 4) && map != was)
        out.push_back(act::Colormap{maps[map]});
    // species-temperature's species (`color-species`): the lightest, or one by name.
    const auto& species = s.frame.definition.species;
    if (s.color == render::ColourMode::SpeciesTemperature && species.size() > 1) {
        std::vector<std::string> names{"lightest"};
        for (std::size_t k = 0; k < species.size(); ++k)
            names.push_back(species[k].name.empty() ? std::to_string(k + 1) : species[k].name);
        int pick = s.color_species ? static_cast<int>(*s.color_species) + 1 : 0;
        const int was_pick = pick;
        auto item = [](void* data, int k, const char** text) {
            *text = (*static_cast<std::vector<std::string>*>(data))[static_cast<std::size_t>(k)].c_str();
            return true;
        };
        if (ImGui::Combo("species", &pick, item, &names, static_cast<int>(names.size())) && pick != was_pick)
            out.push_back(act::ColorSpecies{pick == 0 ? "auto" : names[static_cast<std::size_t>(pick)]});
    }
    ImGui::TextWrapped("zoom %.3gx (wheel on the box; drag to pan)", s.zoom);
    if (s.zoom > 1.0 && ImGui::Button("reset view (v)")) out.push_back(act::ViewReset{});
    bool arrows = s.arrows;
    if (ImGui::Checkbox("arrows", &arrows)) out.push_back(act::Arrows{arrows});
    ImGui::SameLine();
    int trail = s.trail;
    ImGui::SetNextItemWidth(80);
    if (ImGui::SliderInt("trail", &trail, 0, 64) && trail != s.trail) out.push_back(act::Trail{trail});
    ImGui::TextUnformatted("plots:");
    int k = 0;
    for (const char* name : kPlotNames) {
        if (k++ % 4 != 0) ImGui::SameLine();
        bool on = s.plots_off.count(name) == 0;
        if (ImGui::Checkbox(name, &on)) out.push_back(act::Plot{name, on});
    }
}

// Compare mode: a second world beside the first, the same but for one key (chosen here, with the
// value B gets); both restart from time 0. The choice lives in ImGui's state storage until used.
void compare_section(const ExplorerState& s, std::vector<Action>& out) {
    static const char* const keys[] = {"restitution.alpha", "restitution.alpha_t", "gravity",
                                       "walls.bottom.velocity", "driving.strength"};
    static const float lo[] = {0.0f, -1.0f, 0.0f, 0.1f, 0.001f}, hi[] = {1.0f, 1.0f, 2.0f, 5.0f, 10.0f};
    if (s.compare) {
        ImGui::TextWrapped("A: %s = %s (solid), B: %s = %s (dashed), from t = 0", s.compare->key.c_str(),
                           s.compare->first_value.c_str(), s.compare->key.c_str(), s.compare->value.c_str());
        if (ImGui::Button("stop comparing")) out.push_back(act::Compare{"off", ""});
        return;
    }
    ImGuiStorage* store = ImGui::GetStateStorage();
    int* key = store->GetIntRef(ImGui::GetID("compare key"), 0);
    float* value = store->GetFloatRef(ImGui::GetID("compare value"), 0.7f);
    ImGui::Combo("key", key, keys, 5);
    *key = std::clamp(*key, 0, 4);
    ImGui::SliderFloat("B's value", value, lo[*key], hi[*key], "%.3f");
    if (ImGui::Button("compare (restarts both)"))
        out.push_back(act::Compare{keys[*key], number_text(*value)});
}

void averages_section(const ExplorerState& s, std::vector<Action>& out) {
    const EngineFrame& f = s.frame;
    ImGui::TextWrapped("window t = %.2f .. %.2f (%zu samples)", f.window_start, f.live.snapshot.time,
                       f.window_samples);
    if (f.window_reason != "start")
        ImGui::TextWrapped("averages restarted at t = %.2f: %s", f.window_start, f.window_reason.c_str());
    ImGui::TextWrapped("T now %.4g, window mean %.4g", f.temperature, f.temperature_window);
    if (ImGui::Button("reset averages")) out.push_back(act::ResetAverages{});
}

void inspector_section(const ExplorerState& s) {
    const auto& d = s.frame.selected;
    if (!d) {
        ImGui::TextUnformatted("click a disk to inspect it");
        return;
    }
    ImGui::TextWrapped("disk %u, species %s", d->index, d->species_name.c_str());
    ImGui::TextWrapped("r = (%.3f, %.3f)", d->position.x, d->position.y);
    ImGui::TextWrapped("v = (%.4f, %.4f)", d->velocity.x, d->velocity.y);
    ImGui::TextWrapped("spin w = %.4f", d->omega);
    if (std::isfinite(d->local_temperature) && d->local_temperature > 0)
        ImGui::TextWrapped("E_kin / T_local = %.3f", d->kinetic_energy / d->local_temperature);
    else
        ImGui::TextWrapped("E_kin = %.4f (no local T yet)", d->kinetic_energy);
    if (d->collisions.empty()) ImGui::TextUnformatted("no collision seen yet");
    for (const DiskCollision& c : d->collisions)
        ImGui::TextWrapped("t = %.3f  with %u  alpha_1d = %.3f", c.time, c.partner, c.alpha_1d);
}

void log_section(const ExplorerState& s) {
    const auto& log = s.frame.log;
    if (log.empty()) ImGui::TextUnformatted("no parameter change yet");
    const std::size_t from = log.size() > 6 ? log.size() - 6 : 0;
    for (std::size_t k = from; k < log.size(); ++k)
        ImGui::TextWrapped("t = %.2f  %s", log[k].time, log[k].change.c_str());
}

// The disk under pixel (px, py), if any: the nearest centre within its radius (at least 3 px).
std::optional<std::uint32_t> disk_at(const Snapshot& s, const render::BoxLayout& box, float px, float py) {
    const double x = (px - box.left) / box.scale, y = box.y_max - (py - box.top) / box.scale;
    std::optional<std::uint32_t> best;
    double best_d2 = 0.0;
    for (std::uint32_t i = 0; i < s.size(); ++i) {
        double dx = s.position[i].x - x;
        dx -= s.lx * std::round(dx / s.lx);  // periodic in x
        const double dy = s.position[i].y - y;
        const double r = std::max(0.5 * s.species[s.species_of[i]].diameter, 3.0 / box.scale);
        const double d2 = dx * dx + dy * dy;
        if (d2 <= r * r && (!best || d2 < best_d2)) {
            best = i;
            best_d2 = d2;
        }
    }
    return best;
}

// Picking, zoom and pan on the box: a click (press and release without moving) selects the disk
// under the pointer, the wheel zooms about the point under it, a drag moves the view. `box` is
// the box's frame in the picture, `view` how box points map to its pixels (zoomed or not).
void box_mouse_and_highlight(const ExplorerState& s, const render::BoxLayout& box,
                             const render::BoxLayout& view, std::vector<Action>& out) {
    const Snapshot& snap = s.frame.live.snapshot;
    ImGuiIO& io = ImGui::GetIO();
    const float x0 = static_cast<float>(box.left), y0 = static_cast<float>(box.top);
    const float x1 = x0 + static_cast<float>(box.width_px()), y1 = y0 + static_cast<float>(box.height_px());
    auto inside = [&](ImVec2 m) { return m.x >= x0 && m.x < x1 && m.y >= y0 && m.y < y1; };
    auto box_x = [&](float px) { return (px - view.left) / view.scale; };
    auto box_y = [&](float py) { return view.y_max - (py - view.top) / view.scale; };
    if (!io.WantCaptureMouse) {
        const ImVec2 m = io.MousePos;
        if (ImGui::IsMouseReleased(0) && inside(m) && io.MouseDragMaxDistanceSqr[0] < 9.0f)
            out.push_back(act::Select{disk_at(snap, view, m.x, m.y)});
        if (io.MouseWheel != 0.0f && inside(m)) {
            // The box point under the pointer stays under it.
            const double z =
                std::clamp(s.zoom * std::pow(1.25, static_cast<double>(io.MouseWheel)), 1.0, 64.0);
            const double px = box_x(m.x), py = box_y(m.y);
            const double cx = box_x(0.5f * (x0 + x1)), cy = box_y(0.5f * (y0 + y1));
            out.push_back(act::Zoom{z, px + (cx - px) * s.zoom / z, py + (cy - py) * s.zoom / z});
        }
        // A drag with any button pans (the right and middle buttons pan without picking a disk).
        bool dragging = false;
        for (int b = 0; b < 3; ++b)
            dragging = dragging || (ImGui::IsMouseDragging(b, 3.0f) && inside(io.MouseClickedPos[b]));
        if (dragging && s.zoom > 1.0 && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f))
            out.push_back(act::Pan{-io.MouseDelta.x / view.scale, io.MouseDelta.y / view.scale});
    }
    if (s.frame.selected && s.frame.selected->index < snap.size()) {
        const auto& d = *s.frame.selected;
        const float r =
            std::max(4.0f, static_cast<float>(0.5 * snap.species[d.species].diameter * view.scale) + 3);
        const ImVec2 c(static_cast<float>(view.pixel_x(d.position.x)),
                       static_cast<float>(view.pixel_row(d.position.y)));
        if (inside(c)) {  // out of a zoomed view: no ring drawn over the axes
            ImDrawList* list = ImGui::GetForegroundDrawList();
            list->AddCircle(c, r + 1, IM_COL32(255, 255, 255, 255), 32, 2.0f);
            list->AddCircle(c, r, IM_COL32(230, 20, 20, 255), 32, 2.0f);
        }
    }
}

void shortcuts(const ExplorerState& s, std::vector<Action>& out) {
    if (ImGui::GetIO().WantCaptureKeyboard || ImGui::GetIO().KeyCtrl)
        return;  // typing into a widget, or Ctrl+key
    if (ImGui::IsKeyPressed(' ', false))
        out.push_back(s.playing ? Action{act::Pause{}} : Action{act::Play{}});
    if (ImGui::IsKeyPressed('S', false)) out.push_back(act::Step{});
    if (ImGui::IsKeyPressed('R', false)) out.push_back(act::ResetAverages{});
    if (ImGui::IsKeyPressed('P', false)) out.push_back(act::Panel{!s.panel_open});
    if (ImGui::IsKeyPressed('A', false)) out.push_back(act::Arrows{!s.arrows});
    if (ImGui::IsKeyPressed('C', false)) {
        static const char* const modes[] = {"species", "temperature", "speed",
                                            "vx",      "spin",        "species-temperature"};
        out.push_back(act::Color{modes[(static_cast<int>(s.color) + 1) % 6]});
    }
    if (ImGui::IsKeyPressed(kKeyEscape, false)) out.push_back(act::Select{});
    if (ImGui::IsKeyPressed('V', false)) out.push_back(act::ViewReset{});
}

}  // namespace

int panel_width(int frame_width) {
    return std::clamp(frame_width / 4, 260, 340);
}

int key_index(const std::string& name) {
    if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return name[0] - 'a' + 'A';
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return name[0];
    static const std::pair<const char*, int> named[] = {{"space", ' '},
                                                        {"escape", kKeyEscape},
                                                        {"enter", kKeyEnter},
                                                        {"tab", kKeyTab},
                                                        {"backspace", kKeyBackspace},
                                                        {"left", kKeyLeft},
                                                        {"right", kKeyRight},
                                                        {"up", kKeyUp},
                                                        {"down", kKeyDown}};
    for (const auto& [n, k] : named)
        if (name == n) return k;
    return -1;
}

void set_key_map(int* m) {
    m[ImGuiKey_Tab] = kKeyTab;
    m[ImGuiKey_LeftArrow] = kKeyLeft;
    m[ImGuiKey_RightArrow] = kKeyRight;
    m[ImGuiKey_UpArrow] = kKeyUp;
    m[ImGuiKey_DownArrow] = kKeyDown;
    m[ImGuiKey_Backspace] = kKeyBackspace;
    m[ImGuiKey_Space] = ' ';
    m[ImGuiKey_Enter] = kKeyEnter;
    m[ImGuiKey_Escape] = kKeyEscape;
    m[ImGuiKey_A] = 'A';
    m[ImGuiKey_C] = 'C';
    m[ImGuiKey_V] = 'V';
    m[ImGuiKey_X] = 'X';
    m[ImGuiKey_Y] = 'Y';
    m[ImGuiKey_Z] = 'Z';
}

void draw_ui(const ExplorerState& s, const render::BoxLayout& box, const render::BoxLayout& view,
             std::vector<Action>& out) {
    const auto W = static_cast<float>(s.width), H = static_cast<float>(s.height);
    const auto pw = static_cast<float>(panel_width(s.width));
    // Closed, the panel is its title bar in the bottom-right corner, clear of the header.
    const float closed_w = 130.0f, bar_h = ImGui::GetFontSize() + 2 * ImGui::GetStyle().FramePadding.y;
    ImGui::SetNextWindowPos(s.panel_open ? ImVec2(W - pw, 0) : ImVec2(W - closed_w, H - bar_h),
                            ImGuiCond_Always);
    ImGui::SetNextWindowSize(s.panel_open ? ImVec2(pw, H) : ImVec2(closed_w, bar_h), ImGuiCond_Always);
    ImGui::SetNextWindowCollapsed(!s.panel_open, ImGuiCond_Always);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize;
    const bool open = ImGui::Begin("controls (p)", nullptr, flags);
    if (open != s.panel_open) out.push_back(act::Panel{open});
    if (open) {
        ImGui::PushItemWidth(std::round(0.5f * pw));
        const Snapshot& snap = s.frame.live.snapshot;
        ImGui::TextWrapped("t = %.2f   collisions = %llu", snap.time,
                           static_cast<unsigned long long>(snap.counters.collisions));
        if (s.frame.stopped) {  // an inelastic collapse...: the session goes on, the world does not
            const WorldStop& w = *s.frame.stopped;
            const bool collapse = w.reason.find("inelastic collapse") != std::string::npos;
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.05f, 0.05f, 1.0f));
            ImGui::TextWrapped(
                "%s at t = %.4g: raise alpha (or change another parameter), or restart "
                "(hover: the engine's message)",
                collapse ? "inelastic collapse" : "the engine stopped", w.time);
            ImGui::PopStyleColor();
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", stop_notice(w).c_str());
        }
        if (ImGui::Button(s.playing ? "pause" : "play"))
            out.push_back(s.playing ? Action{act::Pause{}} : Action{act::Play{}});
        ImGui::SameLine();
        if (ImGui::Button("step")) out.push_back(act::Step{});
        ImGui::SameLine();
        const bool restart_needed = !s.pending_restart.empty();
        if (ImGui::Button(restart_needed ? "restart (needed)" : "restart")) out.push_back(act::Restart{});
        auto speed = static_cast<float>(s.speed);
        bool fastest = s.speed <= 0;
        if (ImGui::Checkbox("as fast as it goes", &fastest)) out.push_back(act::Speed{fastest ? 0.0 : 10.0});
        if (!fastest &&
            ImGui::SliderFloat("time/s", &speed, 0.1f, 1000.0f, "%.3g", ImGuiSliderFlags_Logarithmic))
            out.push_back(act::Speed{speed});
        if (restart_needed) {
            std::string pending;
            for (const auto& p : s.pending_restart) pending += (pending.empty() ? "" : ", ") + p;
            ImGui::TextWrapped("waiting for restart: %s", pending.c_str());
        }
        if (ImGui::CollapsingHeader("physics (live)", ImGuiTreeNodeFlags_DefaultOpen))
            physics_section(s, out);
        if (ImGui::CollapsingHeader("averages", ImGuiTreeNodeFlags_DefaultOpen)) averages_section(s, out);
        if (ImGui::CollapsingHeader("view", ImGuiTreeNodeFlags_DefaultOpen)) view_section(s, out);
        if (ImGui::CollapsingHeader("compare", s.compare ? ImGuiTreeNodeFlags_DefaultOpen : 0))
            compare_section(s, out);
        if (ImGui::CollapsingHeader("output")) {
            if (ImGui::Button("save PNG")) out.push_back(act::Screenshot{"frame-" + number_text(snap.time)});
            ImGui::SameLine();
            if (s.recording.empty()) {
                if (ImGui::Button("record")) out.push_back(act::RecordStart{"movie.mp4"});
            } else if (ImGui::Button("stop recording")) {
                out.push_back(act::RecordStop{});
            }
            ImGui::SameLine();
            if (ImGui::Button("save run file")) out.push_back(act::SaveRunfile{"explored.toml"});
        }
        if (ImGui::CollapsingHeader("changes", ImGuiTreeNodeFlags_DefaultOpen)) log_section(s);
        if (!s.message.empty()) ImGui::TextWrapped("%s", s.message.c_str());
        ImGui::PopItemWidth();
    }
    ImGui::End();
    if (s.frame.selected) {
        // The inspector: a window in the bottom-left corner, under the box in a wide frame.
        const float iw = std::min(360.0f, W - (s.panel_open ? pw : 0.0f) - 8), ih = 190.0f;
        ImGui::SetNextWindowPos(ImVec2(4, H - ih - 4), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(iw, ih), ImGuiCond_Always);
        if (ImGui::Begin("selected disk (escape: deselect)", nullptr,
                         flags | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoScrollbar))
            inspector_section(s);
        ImGui::End();
    }
    box_mouse_and_highlight(s, box, view, out);
    shortcuts(s, out);
}

}  // namespace vg::app::explore
