#include "app/explore/serve/serve_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <ostream>

#include <nlohmann/json.hpp>

#include "app/cli_errors.hpp"
#include "app/explore/serve/frame_encoding.hpp"
#include "app/explore/ui_panel.hpp"

namespace vg::app::explore {
namespace {

using clock = std::chrono::steady_clock;

// A number where the value reads as one, else the text.
nlohmann::json as_json(const std::optional<std::string>& v) {
    if (!v) return nullptr;
    if (*v == "true" || *v == "false") return *v == "true";
    char* end = nullptr;
    const double d = std::strtod(v->c_str(), &end);
    if (!v->empty() && end == v->c_str() + v->size() && std::isfinite(d)) return d;
    return *v;
}

nlohmann::json state_json(const Explorer& e) {
    const ExplorerState& s = e.state();
    nlohmann::json j;
    for (const char* k : {"time", "collisions", "events", "N", "T", "energy.residual", "playing", "speed"})
        j[k] = as_json(e.value(k));
    nlohmann::json p;
    for (const char* k :
         {"restitution.alpha", "restitution.alpha_t", "gravity", "driving.kind", "driving.strength",
          "walls.bottom.kind", "walls.bottom.velocity", "walls.bottom.temperature", "walls.bottom.amplitude",
          "walls.bottom.frequency", "walls.top.kind", "walls.top.velocity", "walls.top.temperature"})
        p[k] = as_json(e.value(k));
    j["parameters"] = p;
    j["overrides"] = s.overrides;
    j["pending_restart"] = s.pending_restart;
    j["window"] = {{"start", as_json(e.value("window.start"))},
                   {"samples", as_json(e.value("window.samples"))},
                   {"reason", as_json(e.value("window.reason"))},
                   {"T", as_json(e.value("T.window"))}};
    if (s.frame.selected) {
        nlohmann::json d;
        d["index"] = s.frame.selected->index;
        for (const char* f :
             {"species", "x", "y", "vx", "vy", "omega", "energy", "energy_over_T", "collisions"})
            d[f] = as_json(e.value(std::string("selected.") + f));
        j["selected"] = d;
    } else {
        j["selected"] = nullptr;
    }
    j["view"] = {{"color", as_json(e.value("color"))},
                 {"color_species", as_json(e.value("color_species"))},
                 {"arrows", s.arrows},
                 {"panel", s.panel_open ? "open" : "closed"},
                 {"size", as_json(e.value("size"))},
                 {"zoom", as_json(e.value("zoom"))},
                 {"x", as_json(e.value("view.x"))},
                 {"y", as_json(e.value("view.y"))}};
    nlohmann::json plots;
    for (const char* n : kPlotNames) plots[n] = s.plots_off.count(n) == 0;
    j["view"]["plots"] = plots;
    nlohmann::json log = nlohmann::json::array();
    for (const ParameterChange& c : s.frame.log) log.push_back({{"time", c.time}, {"change", c.change}});
    j["log"] = log;
    // A world the engine could not follow (an inelastic collapse...): play and run are refused
    // until a restart or a change of a parameter (which restarts it).
    j["stopped"] = s.frame.stopped ? nlohmann::json{{"reason", s.frame.stopped->reason},
                                                    {"time", s.frame.stopped->time},
                                                    {"notice", stop_notice(*s.frame.stopped)}}
                                   : nlohmann::json(nullptr);
    j["recording"] = s.recording;
    j["message"] = s.message;
    return j;
}

// A browser may write files only inside --out: no absolute names, no "..".
void check_output_name(const std::string& name) {
    const std::filesystem::path p(name);
    if (p.is_absolute())
        throw ActionError{"'" + name + "': the server writes only inside --out; give a relative name"};
    for (const auto& part : p)
        if (part == "..") throw ActionError{"'" + name + "': the server writes only inside --out; no '..'"};
}

void check_for_server(const Action& a) {
    if (const auto* s = std::get_if<act::Screenshot>(&a)) check_output_name(s->name);
    if (const auto* r = std::get_if<act::RecordStart>(&a)) check_output_name(r->file);
    if (const auto* f = std::get_if<act::SaveRunfile>(&a)) check_output_name(f->file);
}

}  // namespace

ServeLoop::ServeLoop(Explorer& e, WebServer& s, const ServeOptions& o, std::ostream& err)
    : explorer_(e), server_(s), options_(o), err_(err), publisher_(s, o.jpeg_quality) {
    explorer_.set_stop_hook([this](const WorldStop& w) { err_ << "vibrogas: " << stop_notice(w) << "\n"; });
}

ServeLoop::~ServeLoop() {
    explorer_.set_stop_hook(nullptr);
}

void ServeLoop::run(const std::function<bool()>& stop) {
    const auto period =
        std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / options_.fps));
    auto next = clock::now();
    while (!stop()) {
        const bool now_due = answer_next_ || !input_.empty();
        const auto wait =
            now_due ? 0 : std::chrono::duration_cast<std::chrono::milliseconds>(next - clock::now()).count();
        for (const ServerRequest& r : server_.take(static_cast<int>(std::max<long>(0, wait)))) handle(r);
        if (answer_next_ || !input_.empty() || clock::now() >= next) {
            frame();
            next = std::max(next + period, clock::now());
        }
    }
}

void ServeLoop::reset_worst() {
    const std::lock_guard lock(stats_mutex_);
    stats_.draw.worst_wall_ms = stats_.draw.worst_cpu_ms = 0;
}

ServeLoopStats ServeLoop::stats() const {
    ServeLoopStats s;
    {
        const std::lock_guard lock(stats_mutex_);
        s = stats_;
    }
    s.publish = publisher_.stats();
    return s;
}

void ServeLoop::handle(const ServerRequest& r) {
    switch (r.kind) {
        case ServerRequest::Kind::PostAction:
            action(r);
            break;
        case ServerRequest::Kind::GetState:
            server_.reply(r.reply_id, 200, "application/json", state_json(explorer_).dump(2) + "\n");
            break;
        case ServerRequest::Kind::GetFrame:
            server_.reply(r.reply_id, 200, "image/png", encode_png(explorer_.image(), 3));
            break;
        case ServerRequest::Kind::Input:
            input(r.body);
            break;
        case ServerRequest::Kind::Viewer:
            break;
    }
}

void ServeLoop::frame() {
    // This frame shows the effect of the input the frames before it took.
    const std::uint32_t shown_seq = taken_seq_;
    answer_next_ = false;
    if (!input_.empty() && !explorer_.input_pending()) {
        PageInput::Event e = input_.pop();
        explorer_.queue_input(e.event);
        taken_seq_ = e.seq;
        answer_next_ = true;
    }
    StageTime draw;
    {
        const StageTimer t(draw);
        try {
            explorer_.draw_frame();
        } catch (const ActionError& e) {
            err_ << "vibrogas: " << e.message
                 << "\n";  // a widget's request refused (e.g. a typed value); the UI goes on
        }
    }
    const EngineFrame& f = explorer_.state().frame;
    const double t = f.live.snapshot.time;
    // A stop counts once this frame shows it (then its time is the stop's): the engine may have
    // stopped after publishing the frame drawn, or, after a restart, shown a stale stopped frame.
    auto stop = explorer_.engine().stopped();
    if (stop && !(f.stopped && f.stopped->serial == stop->serial)) stop.reset();
    for (auto it = runs_.begin(); it != runs_.end();) {
        if (f.world_id != it->world_id) {  // the world restarted (at t = 0): T counts from there
            it->world_id = f.world_id;
            it->until = it->time;
        }
        const bool done = t >= it->until;
        if (done || !explorer_.state().playing || stop) {
            server_.reply(it->reply_id, done ? 200 : 400, "text/plain",
                          done   ? "ok\n"
                          : stop ? "run: " + stop_notice(*stop) + "\n"
                                 : "run: paused before the time had passed\n");
            it = runs_.erase(it);
        } else {
            ++it;
        }
    }
    const bool viewers = server_.viewers() > 0;
    if (viewers) publisher_.offer(explorer_.image(), shown_seq);
    const std::lock_guard lock(stats_mutex_);
    stats_.draw.count += draw.count;
    stats_.draw.wall_ms += draw.wall_ms;
    stats_.draw.cpu_ms += draw.cpu_ms;
    stats_.draw.worst_wall_ms = std::max(stats_.draw.worst_wall_ms, draw.worst_wall_ms);
    stats_.draw.worst_cpu_ms = std::max(stats_.draw.worst_cpu_ms, draw.worst_cpu_ms);
    stats_.offered += viewers ? 1 : 0;
}

void ServeLoop::action(const ServerRequest& r) {
    std::string line = r.body;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    try {
        if (line.find_first_of("\r\n") != std::string::npos) throw ActionError{"one script line per request"};
        const auto a = parse_action(line);
        if (!a) throw ActionError{"the body holds no action (one script line, e.g. 'pause')"};
        check_for_server(*a);
        if (const auto* run = std::get_if<act::Run>(&*a)) {
            if (const auto stop = explorer_.engine().stopped())
                throw ActionError{"run: " + stop_notice(*stop)};
            explorer_.apply(act::Play{});
            const EngineFrame& f = explorer_.state().frame;
            runs_.push_back({r.reply_id, f.live.snapshot.time + run->time, run->time, f.world_id});
            return;
        }
        explorer_.apply(*a);
        server_.reply(r.reply_id, 200, "text/plain", "ok\n");
    } catch (const ActionError& e) {
        server_.reply(r.reply_id, 400, "text/plain", e.message + "\n");
    } catch (const ExpectFailed& e) {
        server_.reply(r.reply_id, 400, "text/plain", e.message + "\n");
    } catch (const UsageError& e) {
        server_.reply(r.reply_id, 400, "text/plain", std::string(e.what()) + "\n");
    }
}

void ServeLoop::input(const std::string& text) {
    const auto size = input_.take(text);
    if (!size || (size->width == explorer_.state().width && size->height == explorer_.state().height)) return;
    try {
        explorer_.apply(act::Size{std::clamp(size->width, render::kMinFrameSide, render::kMaxFrameSide),
                                  std::clamp(size->height, render::kMinFrameSide, render::kMaxFrameSide)});
        input_.clear();  // their pixels were for the old size
    } catch (const ActionError&) {
        // e.g. while recording: the frame keeps its size, the page scales it.
    }
}

}  // namespace vg::app::explore
