#include "app/explore/explorer.hpp"

#include <imgui.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/cli_errors.hpp"
#include "app/explore/parameter_keys.hpp"
#include "app/explore/runfile_writer.hpp"
#include "app/explore/ui_panel.hpp"
#include "app/number_format.hpp"
#include "app/output_files.hpp"
#include "app/render/time_unit.hpp"
#include "render/gl/embedded_files.hpp"
#include "render/output/movie_sink.hpp"
#include "render/output/png_io.hpp"

namespace vg::app::explore {
namespace {

[[noreturn]] void fail(const std::string& message) {
    throw ActionError{message};
}

bool kind_fixes_grid(WallKind k) {
    return k == WallKind::Periodic || k == WallKind::Sinusoidal;
}

}  // namespace

Explorer::Explorer(const ExplorerOptions& options) : Explorer(options, nullptr) {}

Explorer::Explorer(const ExplorerOptions& options, std::unique_ptr<render::GlContext> context)
    : options_(options) {
    state_.run_path = options.run_path;
    state_.overrides = options.set;
    state_.run = load_run_file(options.run_path, options.set);
    state_.width = options.width;
    state_.height = options.height;
    state_.playing = true;
    const auto backend = render::parse_gl_backend(options.backend);
    if (!backend) throw UsageError("unknown --backend '" + options.backend + "' (choose osmesa or egl)");
    try {
        context_ = context ? std::move(context) : render::create_context(*backend);
        render::activate(*context_);
    } catch (const render::RenderUnavailable& e) {
        throw UsageError(std::string(context_ ? "no renderer in the window: " : "no offscreen renderer: ") +
                         e.what());
    }
    try {
        new_renderer(options.width, options.height);
    } catch (const render::ShaderDirError& e) {
        throw UsageError(e.what());
    }
    engine_ = std::make_unique<Engine>(state_.run, options.mode);
    engine_->set_playing(state_.playing);
    take_engine_frame();
}

Explorer::~Explorer() {
    movie_.reset();  // an unfinished movie leaves nothing behind
}

void Explorer::new_renderer(int width, int height) {
    render::RendererOptions o;
    o.width = width;
    o.height = height;
    renderer_ = std::make_unique<render::Renderer>(o);
    styled_ = false;
}

void Explorer::take_engine_frame() {
    if (auto f = engine_->take()) {
        const bool new_stop =
            f->stopped && (!state_.frame.stopped || f->stopped->serial != state_.frame.stopped->serial);
        state_.frame = std::move(*f);
        if (new_stop && stop_hook_) stop_hook_(*state_.frame.stopped);
    }
    for (const std::string& e : engine_->take_errors()) state_.message = "refused: " + e;
    engine_->rethrow_failure();
}

void Explorer::draw_frame() {
    take_engine_frame();
    render::RendererOptions o = renderer_->options();
    o.colour = state_.color;
    o.arrows = state_.arrows;
    o.trail = state_.trail;
    o.panel_width = state_.panel_open ? panel_width(state_.width) : 0;
    o.colourmap = state_.colourmap;
    o.colour_species = state_.color_species;
    o.view = box_view();
    view_changed_ = false;
    // A box too large to draw in every UI frame (10^5 disks take 100-200 ms) is drawn at most every
    // third frame's time, and never in a frame that answers input: the UI answers in the time of
    // the panel and overlay. Only with the engine in its own thread: script mode draws every frame.
    using clock = std::chrono::steady_clock;
    const bool large = engine_->mode() == EngineMode::Threaded && state_.frame.live.snapshot.size() >= 20000;
    o.cache_box = large;
    const auto now = clock::now();
    const bool reuse = large && (!input_.empty() || now - last_box_draw_ < 2 * last_box_duration_);
    const bool pair = !state_.frame.twin.empty();
    o.boxes = pair ? 2 : 1;
    renderer_->set_options(o);

    // With nothing queued the pointer, its buttons and the modifiers stay as the last event left
    // them (a held button stays held, as a drag needs); keys, text and the wheel act once.
    InputFrame in;
    if (!input_.empty()) {
        in = std::move(input_.front());
        input_.pop_front();
        held_ = in;
        held_.key = -1;
        held_.wheel = 0;
        held_.text.clear();
        mouse_x_ = in.x;
        mouse_y_ = in.y;
    } else {
        in = held_;
        in.x = mouse_x_;
        in.y = mouse_y_;
    }
    std::vector<Action> actions;
    render::UiPass pass;
    pass.reuse_box = reuse;
    pass.input = [&](ImGuiIO& io) {
        if (!styled_) {
            ImGui::StyleColorsLight();
            ImGui::GetStyle().WindowRounding = 0.0f;
            set_key_map(io.KeyMap);
            styled_ = true;
        }
        io.MousePos = in.x >= 0 ? ImVec2(in.x, in.y) : ImVec2(-FLT_MAX, -FLT_MAX);
        io.MouseDown[0] = in.down;
        io.MouseDown[1] = in.right;
        io.MouseDown[2] = in.middle;
        io.MouseWheel = in.wheel;
        io.KeyCtrl = in.ctrl;
        io.KeyShift = in.shift;
        for (bool& k : io.KeysDown) k = false;
        if (in.key >= 0) io.KeysDown[in.key] = true;
        if (!in.text.empty()) io.AddInputCharactersUTF8(in.text.c_str());
    };
    pass.widgets = [&] { draw_ui(state_, renderer_->box_layout(), renderer_->view_layout(), actions); };
    const EngineFrame& f = state_.frame;
    render::FrameInfo info;
    info.collision_frequency = f.live.collision_frequency;
    info.time_unit = time_unit(f.definition);
    char buf[96];
    std::snprintf(buf, sizeof buf, "eta0 = %.3g   alpha = %.3g   %s", packing_fraction(f.definition),
                  f.definition.alpha.empty() ? 1.0 : f.definition.alpha.front(),
                  f.stopped        ? "stopped"
                  : state_.playing ? "playing"
                                   : "paused");
    info.parameters = buf;
    if (pair) {
        const EngineFrame& b = f.twin.front();
        const Comparison* c = state_.compare ? &*state_.compare : nullptr;
        const std::string key = c ? c->key : "?";
        info.box_captions = {"A (solid): " + key + " = " + (c ? c->first_value : "?"),
                             "B (dashed): " + key + " = " + (c ? c->value : "?")};
        renderer_->render_pair(f.live.snapshot, b.live.snapshot, info,
                               overlay_plots(shown_plots(f.live.plots, state_.plots_off),
                                             shown_plots(b.live.plots, state_.plots_off)),
                               image_, pass);
    } else {
        renderer_->render(f.live.snapshot, info, shown_plots(f.live.plots, state_.plots_off), image_, pass);
    }
    if (!reuse) {
        last_box_draw_ = clock::now();
        last_box_duration_ = last_box_draw_ - now;
    }
    if (movie_) movie_->push(image_);
    if (frame_hook_) frame_hook_();
    for (const Action& a : actions) apply(a);
}

void Explorer::settle() {
    while (!input_.empty()) draw_frame();
}

void Explorer::queue_click(float x, float y) {
    // Hover, press, release: ImGui's buttons act on the release over the item they were pressed on.
    input_.push_back({x, y, false, -1});
    input_.push_back({x, y, true, -1});
    input_.push_back({x, y, false, -1});
}

std::string Explorer::output_path(const std::string& name) const {
    const std::filesystem::path p(name);
    return p.is_absolute() ? name : (std::filesystem::path(options_.out_dir) / p).string();
}

void Explorer::post_to_both(EngineCommand first, std::optional<EngineCommand> second) {
    if (second)
        engine_->post_both(std::move(first), std::move(*second));
    else
        engine_->post(std::move(first));
}

void Explorer::set(const act::Set& s) {
    const std::string assignment = s.key + "=" + s.value;
    std::vector<std::string> overrides = state_.overrides;
    overrides.push_back(assignment);
    RunFile next;
    try {
        next = load_run_file(state_.run_path, overrides);
    } catch (const UsageError& e) {
        fail(e.what());
    }
    const std::string change = s.key + " = " + s.value;
    KeyEffect effect = key_effect(s.key);
    const WorldDef now = state_.frame.definition;
    const WorldDef wanted = resolve(next.world);
    if (effect == KeyEffect::Live &&
        (wanted.bottom.kind != now.bottom.kind || wanted.top.kind != now.top.kind) &&
        (kind_fixes_grid(wanted.bottom.kind) || kind_fixes_grid(now.bottom.kind) ||
         kind_fixes_grid(wanted.top.kind) || kind_fixes_grid(now.top.kind)))
        effect = KeyEffect::Restart;  // a periodic or sinusoidal wall fixes the cell grid
    // Compare mode: the second world gets the change too, and keeps its own value of the compared key.
    std::optional<RunFile> second;
    if (state_.compare) {
        std::vector<std::string> o2 = overrides;
        o2.push_back(state_.compare->key + "=" + state_.compare->value);
        try {
            second = load_run_file(state_.run_path, o2);
        } catch (const UsageError& e) {
            fail(std::string("compare mode's second world: ") + e.what());
        }
    }
    // A stopped world (an inelastic collapse...) cannot go on: a change to what it is restarts it
    // now, with the changes that waited for a restart.
    if (effect != KeyEffect::Averages && engine_->stopped()) {
        std::string changes;
        for (const auto& p : state_.pending_restart) changes += p + ", ";
        changes += change + " (the world had stopped)";
        post_to_both(cmd::Rebuild{next, changes},
                     second ? std::optional<EngineCommand>(cmd::Rebuild{*second, changes}) : std::nullopt);
        state_.pending_restart.clear();
    } else {
        switch (effect) {
            case KeyEffect::Live:
                post_to_both(cmd::ApplyLive{live_parameters(wanted), next, change},
                             second ? std::optional<EngineCommand>(cmd::ApplyLive{
                                          live_parameters(resolve(second->world)), *second, change})
                                    : std::nullopt);
                break;
            case KeyEffect::Averages:
                post_to_both(cmd::ResetAverages{next, change},
                             second ? std::optional<EngineCommand>(cmd::ResetAverages{*second, change})
                                    : std::nullopt);
                break;
            case KeyEffect::Restart:
                state_.pending_restart.push_back(change);
                break;
        }
    }
    if (second) state_.compare->run = *second;
    if (engine_->mode() == EngineMode::Lockstep) {
        try {
            engine_->flush();
        } catch (const std::invalid_argument& e) {
            fail(std::string("the engine refused ") + change + ": " + e.what());
        }
        take_engine_frame();
    }
    state_.overrides = std::move(overrides);
    state_.run = std::move(next);
}

render::BoxView Explorer::box_view() const {
    const Snapshot& s = state_.frame.live.snapshot;
    render::BoxView v;
    v.zoom = state_.zoom;
    const double height = s.y_max() - s.y_min();
    if (std::isfinite(state_.view_x) && s.lx > 0) v.cx = state_.view_x / s.lx;
    if (std::isfinite(state_.view_y) && height > 0) v.cy = (state_.view_y - s.y_min()) / height;
    return v;
}

void Explorer::set_view(double zoom, double x, double y) {
    // The centre kept where the view stays inside the box, so a pan beyond an edge costs nothing
    // to come back from.
    const Snapshot& s = state_.frame.live.snapshot;
    const double lo_y = s.y_min(), height = s.y_max() - s.y_min();
    const double w = s.lx / zoom, h = height / zoom;
    view_changed_ = true;
    state_.zoom = zoom;
    state_.view_x = std::clamp(std::isfinite(x) ? x : 0.5 * s.lx, 0.5 * w, s.lx - 0.5 * w);
    state_.view_y =
        std::clamp(std::isfinite(y) ? y : lo_y + 0.5 * height, lo_y + 0.5 * h, lo_y + height - 0.5 * h);
}

void Explorer::compare(const act::Compare& c) {
    if (c.key == "off") {
        if (!state_.compare) fail("compare off: compare mode is not on");
        engine_->post(cmd::Compare{state_.run, std::nullopt, "compare off"});
        state_.compare.reset();
    } else {
        if (key_effect(c.key) == KeyEffect::Averages)
            fail("compare " + c.key + ": both worlds would be the same (it changes only what is measured)");
        std::vector<std::string> o2 = state_.overrides;
        o2.push_back(c.key + "=" + c.value);
        Comparison next;
        try {
            next.run = load_run_file(state_.run_path, o2);
        } catch (const UsageError& e) {
            fail(std::string("compare: ") + e.what());
        }
        // The first world's value as the run file holds it (a restart key may wait for restart).
        const auto first = value(c.key);
        next.key = c.key;
        next.value = c.value;
        std::string given = "(the run file's)";
        for (const std::string& o : state_.overrides)
            if (o.rfind(c.key + "=", 0) == 0) given = o.substr(c.key.size() + 1);
        next.first_value = first ? *first : given;
        // Both worlds from time 0 with the same seed: they differ in this key alone. Changes
        // waiting for a restart are made now.
        engine_->post(cmd::Compare{state_.run, next.run, "compare " + c.key + " " + c.value});
        state_.pending_restart.clear();
        state_.compare = std::move(next);
    }
    if (engine_->mode() == EngineMode::Lockstep) {
        try {
            engine_->flush();
        } catch (const std::exception& e) {
            fail(std::string("compare: ") + e.what());
        }
        take_engine_frame();
    }
}

void Explorer::run_for(double t) {
    if (engine_->mode() != EngineMode::Lockstep) fail("'run' is for script mode");
    // Frames at a fixed simulated-time rate; the last one ends exactly at t.
    const auto frames = static_cast<long>(std::ceil(t / options_.frame_dt - 1e-9));
    const double start = state_.frame.live.snapshot.time;
    double done = 0.0;
    for (long k = 1; k <= frames; ++k) {
        const double target = k == frames ? t : options_.frame_dt * static_cast<double>(k);
        if (state_.playing) engine_->advance(start + target - (start + done), options_.samples_per_frame);
        done = target;
        draw_frame();
    }
}

void Explorer::stop_recording() {
    if (!movie_) fail("'record stop' with no recording running");
    movie_->finish();
    movie_.reset();
    // The movie's sidecar: what the movie shows, every parameter change with its simulated time.
    nlohmann::json j;
    j["movie"] = movie_path_;
    j["run_file"] = state_.run_path;
    j["overrides"] = state_.overrides;
    j["changes"] = nlohmann::json::array();
    for (const ParameterChange& c : state_.frame.log)
        j["changes"].push_back({{"time", c.time}, {"change", c.change}});
    write_json(movie_path_ + ".json", j);
    state_.message = "recorded " + movie_path_;
    state_.recording.clear();
}

void Explorer::apply(const Action& action) {
    std::visit(
        [&](const auto& a) {
            using T = std::decay_t<decltype(a)>;
            if constexpr (std::is_same_v<T, act::Size>) {
                if (movie_) fail("size cannot change while recording (record stop first)");
                if (a.width < render::kMinFrameSide || a.height < render::kMinFrameSide ||
                    a.width > render::kMaxFrameSide || a.height > render::kMaxFrameSide)
                    fail("size " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                         ": each side must be " + std::to_string(render::kMinFrameSide) + ".." +
                         std::to_string(render::kMaxFrameSide));
                new_renderer(a.width, a.height);
                state_.width = a.width;
                state_.height = a.height;
                input_.clear();
                draw_frame();
            } else if constexpr (std::is_same_v<T, act::Set>) {
                set(a);
            } else if constexpr (std::is_same_v<T, act::Restart>) {
                std::string change;
                for (const auto& p : state_.pending_restart) change += (change.empty() ? "" : ", ") + p;
                post_to_both(cmd::Rebuild{state_.run, change},
                             state_.compare
                                 ? std::optional<EngineCommand>(cmd::Rebuild{state_.compare->run, change})
                                 : std::nullopt);
                state_.pending_restart.clear();
                if (engine_->mode() == EngineMode::Lockstep) {
                    try {
                        engine_->flush();
                    } catch (const UsageError& e) {
                        fail(std::string("restart: ") + e.what());
                    }
                    take_engine_frame();
                }
            } else if constexpr (std::is_same_v<T, act::Run>) {
                run_for(a.time);
            } else if constexpr (std::is_same_v<T, act::Pause>) {
                state_.playing = false;
                engine_->set_playing(false);
            } else if constexpr (std::is_same_v<T, act::Play>) {
                if (const auto stop = engine_->stopped()) fail("play: " + stop_notice(*stop));
                state_.playing = true;
                engine_->set_playing(true);
            } else if constexpr (std::is_same_v<T, act::Step>) {
                engine_->post(cmd::Step{a});
                if (engine_->mode() == EngineMode::Lockstep) {
                    engine_->flush();
                    take_engine_frame();
                }
            } else if constexpr (std::is_same_v<T, act::Speed>) {
                state_.speed = a.per_second;
                engine_->set_speed(a.per_second);
            } else if constexpr (std::is_same_v<T, act::Color>) {
                const auto mode = render::parse_colour_mode(a.mode);
                if (!mode)
                    fail("unknown colour mode '" + a.mode + "' (choose from " +
                         list_names(render::kColourModes, ", ") + ")");
                state_.color = *mode;
            } else if constexpr (std::is_same_v<T, act::Colormap>) {
                if (a.name == "auto") {
                    state_.colourmap.reset();
                } else {
                    const auto map = value_of(render::kContinuousColourmaps, a.name);
                    if (!map)
                        fail("unknown colourmap '" + a.name + "' (choose from " +
                             list_names(render::kContinuousColourmaps, ", ") +
                             ", or auto; species always use tab10)");
                    state_.colourmap = *map;
                }
            } else if constexpr (std::is_same_v<T, act::ColorSpecies>) {
                // A species by name, or by number from 1 (as render --color-species).
                const auto& species = state_.frame.definition.species;
                std::string names;
                std::optional<std::size_t> pick;
                for (std::size_t k = 0; k < species.size(); ++k) {
                    const std::string name =
                        species[k].name.empty() ? std::to_string(k + 1) : species[k].name;
                    names += (k ? ", " : "") + name;
                    if (name == a.name || std::to_string(k + 1) == a.name) pick = pick.value_or(k);
                }
                if (a.name == "auto") {
                    state_.color_species.reset();
                } else if (!pick) {
                    fail("color-species " + a.name + ": no such species (the run has " + names +
                         "; or auto, the lightest)");
                } else {
                    state_.color_species = *pick;
                }
            } else if constexpr (std::is_same_v<T, act::Zoom>) {
                set_view(a.factor, a.x.value_or(state_.view_x), a.y.value_or(state_.view_y));
            } else if constexpr (std::is_same_v<T, act::Pan>) {
                set_view(state_.zoom, state_.view_x + a.dx, state_.view_y + a.dy);
            } else if constexpr (std::is_same_v<T, act::ViewReset>) {
                set_view(1.0, std::nan(""), std::nan(""));
            } else if constexpr (std::is_same_v<T, act::Arrows>) {
                state_.arrows = a.on;
            } else if constexpr (std::is_same_v<T, act::Trail>) {
                state_.trail = a.frames;
            } else if constexpr (std::is_same_v<T, act::Plot>) {
                bool known = false;
                for (const char* n : kPlotNames) known = known || a.name == n;
                if (!known) fail("unknown plot '" + a.name + "' (the plots: eta, T, A, gamma, Pyy, cx, mu)");
                if (a.on)
                    state_.plots_off.erase(a.name);
                else
                    state_.plots_off.insert(a.name);
            } else if constexpr (std::is_same_v<T, act::ResetAverages>) {
                engine_->post(cmd::ResetAverages{std::nullopt, ""});
                if (state_.compare) engine_->post(cmd::ResetAverages{std::nullopt, ""}, true);
                if (engine_->mode() == EngineMode::Lockstep) {
                    engine_->flush();
                    take_engine_frame();
                }
            } else if constexpr (std::is_same_v<T, act::Panel>) {
                state_.panel_open = a.open;
            } else if constexpr (std::is_same_v<T, act::Click>) {
                // The part of the box in view (all of it unless zoomed), as the next frame draws it.
                if (view_changed_) draw_frame();
                const render::BoxLayout& b = renderer_->view_layout();
                const render::BoxLayout& frame = renderer_->box_layout();
                const double x0 = (frame.left - b.left) / b.scale, x1 = x0 + frame.width_px() / b.scale;
                if (!(a.x >= std::max(0.0, x0) && a.x <= std::min(b.lx, x1) && a.y >= b.y_min &&
                      a.y <= b.y_max))
                    fail("click " + shortest(a.x) + " " + shortest(a.y) + " is outside the box in view (x " +
                         significant(std::max(0.0, x0), 6) + ".." + significant(std::min(b.lx, x1), 6) +
                         ", y " + significant(b.y_min, 6) + ".." + significant(b.y_max, 6) + ")");
                queue_click(static_cast<float>(b.pixel_x(a.x)), static_cast<float>(b.pixel_row(a.y)));
                settle();
            } else if constexpr (std::is_same_v<T, act::ClickPixel>) {
                if (a.x < 0 || a.y < 0 || a.x >= state_.width || a.y >= state_.height)
                    fail("click-pixel " + std::to_string(a.x) + " " + std::to_string(a.y) +
                         " is outside the " + std::to_string(state_.width) + "x" +
                         std::to_string(state_.height) + " frame");
                queue_click(static_cast<float>(a.x) + 0.5f, static_cast<float>(a.y) + 0.5f);
                settle();
            } else if constexpr (std::is_same_v<T, act::Key>) {
                const int k = key_index(a.name);
                if (k < 0)
                    fail("unknown key '" + a.name +
                         "' (letters a-z, digits, space, escape, enter, tab, backspace, left, right, up, "
                         "down)");
                input_.push_back({mouse_x_, mouse_y_, false, k});
                input_.push_back({mouse_x_, mouse_y_, false, -1});
                settle();
            } else if constexpr (std::is_same_v<T, act::Select>) {
                if (a.disk && *a.disk >= state_.frame.live.snapshot.size())
                    fail("no disk " + std::to_string(*a.disk) + " (there are " +
                         std::to_string(state_.frame.live.snapshot.size()) + ")");
                state_.selected = a.disk;
                engine_->post(cmd::SelectDisk{a.disk});
                if (engine_->mode() == EngineMode::Lockstep) {
                    engine_->flush();
                    take_engine_frame();
                }
            } else if constexpr (std::is_same_v<T, act::Screenshot>) {
                draw_frame();
                const std::string path = output_path(a.name + ".png");
                render::write_png(path, image_, 6);
                state_.message = "saved " + path;
            } else if constexpr (std::is_same_v<T, act::RecordStart>) {
                if (movie_) fail("a recording is already running (" + movie_path_ + ")");
                const auto format = render::movie_format_for(a.file);
                if (!format) fail("record start " + a.file + ": the name must end in .mp4, .webm or .gif");
                render::MovieOptions mo;
                mo.format = *format;
                mo.width = state_.width;
                mo.height = state_.height;
                if (const std::string problem = render::check_movie_options(mo); !problem.empty())
                    fail("record start " + a.file + ": " + problem);
                movie_path_ = output_path(a.file);
                try {
                    movie_ = std::make_unique<render::MovieSink>(movie_path_, mo);
                } catch (const std::exception& e) {
                    fail("record start " + a.file + ": " + e.what());
                }
                state_.recording = movie_path_;
            } else if constexpr (std::is_same_v<T, act::RecordStop>) {
                stop_recording();
            } else if constexpr (std::is_same_v<T, act::SaveRunfile>) {
                const std::string path = output_path(a.file);
                write_file_atomic(path, runfile_text(state_.run_path, state_.overrides, state_.frame.log,
                                                     state_.frame.live.snapshot.time));
                state_.message = "saved " + path;
            } else if constexpr (std::is_same_v<T, act::Compare>) {
                compare(a);
            } else if constexpr (std::is_same_v<T, act::Expect>) {
                const auto v = value(a.key);
                if (!v) fail("expect: unknown key '" + a.key + "'");
                auto as_number = [](const std::string& t) -> std::optional<double> {
                    char* end = nullptr;
                    const double d = std::strtod(t.c_str(), &end);
                    if (t.empty() || end != t.c_str() + t.size()) return std::nullopt;
                    return d;
                };
                const auto x = as_number(*v), y = as_number(a.value);
                bool ok = false;
                if (x && y) {
                    switch (a.op) {
                        case act::Op::Less:
                            ok = *x < *y;
                            break;
                        case act::Op::LessEq:
                            ok = *x <= *y;
                            break;
                        case act::Op::Greater:
                            ok = *x > *y;
                            break;
                        case act::Op::GreaterEq:
                            ok = *x >= *y;
                            break;
                        case act::Op::Equal:
                            ok = std::abs(*x - *y) <= 1e-9 * std::max(1.0, std::abs(*y));
                            break;
                        case act::Op::NotEqual:
                            ok = !(std::abs(*x - *y) <= 1e-9 * std::max(1.0, std::abs(*y)));
                            break;
                    }
                } else if (a.op == act::Op::Equal || a.op == act::Op::NotEqual) {
                    ok = (*v == a.value) == (a.op == act::Op::Equal);
                } else {
                    fail("expect " + a.key + ": '" + *v + "' is not a number; compare it with == or !=");
                }
                if (!ok)
                    throw ExpectFailed{"expected " + to_line(action).substr(7) + ", but " + a.key + " is " +
                                       *v};
            }
        },
        action);
}

}  // namespace vg::app::explore
