#include "app/explore/serve/serve_mode.hpp"

#include <chrono>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <ostream>

#include <nlohmann/json.hpp>

#include "app/cli_errors.hpp"
#include "app/explore/serve/explore_page.hpp"
#include "app/explore/serve/frame_encoding.hpp"
#include "app/explore/serve/web_server.hpp"
#include "app/explore/ui_panel.hpp"
#include "app/stop_signal.hpp"

namespace vg::app::explore {
namespace {

using clock = std::chrono::steady_clock;

bool all_digits(const std::string& s) {
    if (s.empty() || s.size() > 5) return false;
    for (char c : s)
        if (c < '0' || c > '9') return false;
    return true;
}

bool is_loopback(const std::string& address) {
    return address == "::1" || address.rfind("127.", 0) == 0;
}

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
                 {"arrows", s.arrows},
                 {"panel", s.panel_open ? "open" : "closed"},
                 {"size", as_json(e.value("size"))}};
    nlohmann::json plots;
    for (const char* n : kPlotNames) plots[n] = s.plots_off.count(n) == 0;
    j["view"]["plots"] = plots;
    nlohmann::json log = nlohmann::json::array();
    for (const ParameterChange& c : s.frame.log) log.push_back({{"time", c.time}, {"change", c.change}});
    j["log"] = log;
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

struct PendingRun {  // a POST /action `run T`: answered when the simulated time has passed
    std::uint64_t reply_id;
    double until;
};

class ServeLoop {
  public:
    ServeLoop(Explorer& e, WebServer& s, const ServeOptions& o) : explorer_(e), server_(s), options_(o) {}

    void handle(const ServerRequest& r) {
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

    void frame() {
        if (!pending_.empty() && !explorer_.input_pending()) {
            explorer_.queue_input(pending_.front().event);
            drawn_seq_ = pending_.front().seq;
            pending_.pop_front();
        }
        explorer_.draw_frame();
        const double t = explorer_.state().frame.live.snapshot.time;
        for (auto it = runs_.begin(); it != runs_.end();) {
            if (t >= it->until || !explorer_.state().playing) {
                server_.reply(it->reply_id, t >= it->until ? 200 : 400, "text/plain",
                              t >= it->until ? "ok\n" : "run: paused before the time had passed\n");
                it = runs_.erase(it);
            } else {
                ++it;
            }
        }
        if (server_.viewers() > 0)
            server_.publish_frame(encode_jpeg(explorer_.image(), options_.jpeg_quality), drawn_seq_);
    }

  private:
    struct Pending {
        Explorer::InputEvent event;
        std::uint32_t seq;
    };

    void action(const ServerRequest& r) {
        std::string line = r.body;
        while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
        try {
            if (line.find_first_of("\r\n") != std::string::npos)
                throw ActionError{"one script line per request"};
            const auto a = parse_action(line);
            if (!a) throw ActionError{"the body holds no action (one script line, e.g. 'pause')"};
            check_for_server(*a);
            if (const auto* run = std::get_if<act::Run>(&*a)) {
                explorer_.apply(act::Play{});
                runs_.push_back({r.reply_id, explorer_.state().frame.live.snapshot.time + run->time});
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

    // The page's messages (JSON): pointer {x, y, down}, wheel {x, y, dy}, key {name}, size {width,
    // height}; each with its sequence number `seq`. Anything else is dropped: a page cannot stop
    // the explorer.
    void input(const std::string& text) {
        const nlohmann::json m = nlohmann::json::parse(text, nullptr, false);
        if (!m.is_object()) return;
        const std::string type = m.value("type", "");
        const auto seq = m.value("seq", std::uint32_t{0});
        auto number = [&](const char* k) {
            return m.contains(k) && m[k].is_number() ? m[k].get<float>() : 0.0f;
        };
        if (type == "pointer") {
            pointer_ = {number("x"), number("y"), m.value("down", false), -1, 0};
            // Moves with the button unchanged fold into one event: the pointer is where it is now.
            if (!pending_.empty() && pending_.back().event.key < 0 && pending_.back().event.wheel == 0 &&
                pending_.back().event.down == pointer_.down)
                pending_.back() = {pointer_, seq};
            else
                pending_.push_back({pointer_, seq});
        } else if (type == "wheel") {
            Explorer::InputEvent e = pointer_;
            e.wheel = -number("dy") / 100.0f;
            pending_.push_back({e, seq});
            pending_.push_back({pointer_, seq});
        } else if (type == "key") {
            const int k = key_index(m.value("name", ""));
            if (k < 0) return;
            Explorer::InputEvent e = pointer_;
            e.key = k;
            pending_.push_back({e, seq});
            pending_.push_back({pointer_, seq});
        } else if (type == "size") {
            const int w = m.value("width", 0), h = m.value("height", 0);
            if (w == explorer_.state().width && h == explorer_.state().height) return;
            try {
                explorer_.apply(act::Size{std::clamp(w, render::kMinFrameSide, render::kMaxFrameSide),
                                          std::clamp(h, render::kMinFrameSide, render::kMaxFrameSide)});
                pending_.clear();
            } catch (const ActionError&) {
                // e.g. while recording: the frame keeps its size, the page scales it.
            }
        }
        if (pending_.size() > 256) pending_.erase(pending_.begin(), pending_.end() - 256);
    }

    Explorer& explorer_;
    WebServer& server_;
    const ServeOptions& options_;
    std::deque<Pending> pending_;
    Explorer::InputEvent pointer_;
    std::uint32_t drawn_seq_ = 0;
    std::vector<PendingRun> runs_;
};

}  // namespace

ListenAddress parse_listen_address(const std::string& text) {
    ListenAddress a;
    std::string port = text;
    const auto colon = text.rfind(':');
    if (colon != std::string::npos) {
        a.address = text.substr(0, colon);
        port = text.substr(colon + 1);
        if (a.address.size() >= 2 && a.address.front() == '[' && a.address.back() == ']')
            a.address = a.address.substr(1, a.address.size() - 2);
        if (a.address.empty()) throw UsageError("--serve " + text + ": the address before ':' is empty");
    }
    if (!all_digits(port) || std::stoi(port) > 65535)
        throw UsageError("--serve " + text +
                         ": give [ADDR:]PORT with PORT 0..65535 (0: a free port), e.g. 8080");
    a.port = static_cast<unsigned short>(std::stoi(port));
    return a;
}

int serve(Explorer& explorer, const ServeOptions& options, std::ostream& out, std::ostream& err) {
    const std::string& token = options.token;
    const StopSignal stop;
    WebServer server(options.listen.address, options.listen.port, token, std::string(explore_page()));
    const std::string& addr = options.listen.address;
    const std::string host = addr.find(':') != std::string::npos ? "[" + addr + "]" : addr;
    out << "explore: open http://" << host << ":" << server.port() << "/?token=" << token << std::endl;
    if (!is_loopback(addr))
        err << "vibrogas: warning: --serve " << addr
            << " answers beyond this machine; anyone who learns the URL controls the explorer (an SSH tunnel "
               "to "
               "127.0.0.1 is safer, see the README)\n";
    ServeLoop loop(explorer, server, options);
    const auto period =
        std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / options.fps));
    auto next = clock::now();
    int status = kExitOk;
    try {
        while (!stop.requested()) {
            const auto now = clock::now();
            const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(next - now).count();
            for (const ServerRequest& r : server.take(static_cast<int>(std::max<long>(0, wait))))
                loop.handle(r);
            if (clock::now() >= next) {
                loop.frame();
                next = std::max(next + period, clock::now());
            }
        }
    } catch (const std::exception& e) {
        print_error(e.what(), err);
        status = kExitRunFailed;
    }
    server.stop();
    if (!explorer.state().recording.empty()) {
        try {
            explorer.apply(act::RecordStop{});
            err << "vibrogas: " << explorer.state().message << "\n";
        } catch (const std::exception& e) {
            print_error(std::string("finishing the recording: ") + e.what(), err);
            status = kExitRunFailed;
        }
    }
    if (status == kExitOk && stop.requested()) return 128 + stop.signal();
    return status;
}

}  // namespace vg::app::explore
