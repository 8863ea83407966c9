// `vibrogas explore`: the interactive explorer. Its front-ends: a window (the default where a display
// exists; window/), script mode (--script), the browser (--serve) and the UI benchmark
// (--benchmark); each only queues input and shows Explorer::image().
#include <time.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/output_files.hpp"

#ifdef VIBROGAS_HAS_RENDER
#include "app/explore/explorer.hpp"
#include "app/explore/script.hpp"
#include "app/explore/serve/access_token.hpp"
#include "app/explore/serve/serve_mode.hpp"
#include "app/explore/ui_panel.hpp"
#ifdef VIBROGAS_HAS_WINDOW
#include "app/explore/window/window_mode.hpp"
#endif
#endif

namespace vg::app {
namespace {

struct ExploreOptions {
    std::string run_file;
    std::vector<std::string> set;
    std::string script;
    std::string out = ".";
    std::string size = "1280x720";
    double frame_dt = 0.5;
    double benchmark = 0.0;
    std::string backend = "osmesa";
    std::string serve;  // [ADDR:]PORT of the browser front-end
    std::string token_file;
    bool window = false;          // --window: show the script's frames in a window too
    bool window_capture = false;  // --window-capture: save what the window shows at each screenshot
};

const char* const kFooter = R"(
Controls (the panel on the right; collapse it with its arrow or p):
  play/pause, step (one collision), restart (applies changes that need a new world), speed
  (simulated time per second, or as fast as it goes); live physics applied at an event boundary:
  alpha (alpha_ij of a mixture), alpha_t, gravity, each wall's kind (elastic, sawtooth, thermal)
  with its v0 or T0, white-noise driving and its strength; colour mode and colormap, arrows, trail,
  the plots shown; reset averages (a parameter change restarts the averaging window, and the panel
  says so); compare (a second world with one key changed, side by side, profiles overlaid); a
  click on a disk opens the inspector (species, position, velocity, spin, E_kin / T_local, its
  last collisions) and highlights it; the wheel over the box zooms about the pointer, a drag pans,
  "reset view" (v) shows the whole box; save PNG, record a movie, save the run file.
Keys: space play/pause, s step, r reset averages, p panel, c next colour mode, a arrows,
  v reset the view, escape deselect.

Script verbs (one a line, # comments):
  size WxH | set KEY VALUE (run-file keys, e.g. set restitution.alpha 0.7) | restart
  run T (let T of simulated time pass while playing, drawing a UI frame every --frame-dt)
  pause | play | step [collision|event|T] | speed X|max | color MODE | arrows on|off
  colormap viridis|magma|coolwarm|auto (continuous colour modes; auto: each mode's own)
  color-species NAME|NUMBER|auto (the species color species-temperature colours; auto: the lightest)
  zoom F [X Y] (F = 1..64 times the whole box, centred on box point X Y) | pan DX DY (sigma)
  view reset | trail K (0..64 past frames)
  plot eta|T|A|gamma|Pyy|cx|mu on|off | reset-averages | panel open|closed
  click X Y (box coordinates, sigma, in view) | click-pixel X Y | key NAME | select I|none
  screenshot NAME (OUT/NAME.png) | record start FILE | record stop (FILE.json: the changes)
  save-runfile FILE
  compare KEY VALUE (both worlds restart from the run file; the second with KEY = VALUE; they run
    in lockstep, drawn side by side with overlaid profiles) | compare off
  expect KEY OP VALUE (OP: < <= > >= == !=; keys: time, collisions, T, T.window, window.start,
    energy.residual, selected, selected.species|x|y|vx|vy|omega|energy_over_T, plot.NAME,
    panel, color, colormap, zoom, view.x, view.y, playing, log.size, restitution.alpha, gravity,
    walls.bottom.kind, ..., stopped, stopped.time, stopped.reason, compare,
    compare.time|T|T.window|N|restitution.alpha|gravity)
A line that cannot run stops the script with FILE:LINE (exit 2); a failed expect exits 1; an
  inelastic collapse (the engine cannot go on) stops the script with its message (exit 1).
Window and browser: an inelastic collapse stops the world, not the explorer: the panel says so
  (and stderr, and /state.json's "stopped"); play, step and run are refused until a set (any key
  that changes the world: it restarts with it, e.g. set restitution.alpha 0.9) or a restart.

Window (the default, where DISPLAY is set): the frame in a window of --size; the mouse (click,
  drag, wheel) and the keys above go to the panel and the box. Close the window, or Ctrl-C, to quit
  (a running recording is finished). With --script and --window the window shows the script's
  frames in lockstep (its own input is not used, so the frames are the script mode's) and closes
  at the script's end. Tests: xvfb-run -a -s "-screen 0 1280x720x24" vibrogas explore ...

Browser (--serve [ADDR:]PORT): prints "explore: open http://ADDR:PORT/?token=TOKEN"; open it (over
  ssh -L 8080:localhost:8080 HOST from elsewhere). The page shows the frames and sends the mouse,
  wheel and keys to this UI; every tab shares it. API (token as ?token= or Authorization: Bearer):
  GET /state.json, GET /frame.png, POST /action with one script line (200 ok, 400 and the error).
  Ctrl-C or SIGTERM stops the server and finishes a running recording.
)";

#ifdef VIBROGAS_HAS_RENDER

std::pair<int, int> parse_frame_size(const std::string& text) {
    try {
        const auto a = explore::parse_action("size " + text);
        const auto size = std::get<explore::act::Size>(*a);
        if (size.width < render::kMinFrameSide || size.height < render::kMinFrameSide ||
            size.width > render::kMaxFrameSide || size.height > render::kMaxFrameSide)
            throw explore::ActionError{"each side must be " + std::to_string(render::kMinFrameSide) + ".." +
                                       std::to_string(render::kMaxFrameSide) + " pixels"};
        return {size.width, size.height};
    } catch (const explore::ActionError& e) {
        throw UsageError("--size " + text + ": " + e.message);
    }
}

// CPU time of the calling thread, in ms (on a loaded machine the wall time says more about the
// neighbours than about the explorer).
double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// The UI frame time with the engine paused (drawing alone), then while it runs flat out in its
// own thread, and how many new engine frames (frames of motion) reach the screen per second.
int run_benchmark(const ExploreOptions& o) {
    explore::ExplorerOptions eo;
    eo.run_path = o.run_file;
    eo.set = o.set;
    eo.mode = explore::EngineMode::Threaded;
    std::tie(eo.width, eo.height) = parse_frame_size(o.size);
    eo.backend = o.backend;
    explore::Explorer explorer(eo);
    explorer.apply(explore::act::Speed{0.0});
    using clock = std::chrono::steady_clock;
    auto measure = [&](const char* what, double seconds) {
        const auto start = clock::now();
        int frames = 0, motion = 0;
        double worst = 0.0, sum = 0.0;
        const double cpu0 = thread_cpu_ms();
        double last_time = explorer.state().frame.live.snapshot.time;
        const double t0 = last_time;
        while (std::chrono::duration<double>(clock::now() - start).count() < seconds) {
            const auto f0 = clock::now();
            explorer.draw_frame();
            const double ms = std::chrono::duration<double, std::milli>(clock::now() - f0).count();
            sum += ms;
            worst = std::max(worst, ms);
            ++frames;
            const double t = explorer.state().frame.live.snapshot.time;
            if (t != last_time) ++motion;
            last_time = t;
        }
        const double wall = std::chrono::duration<double>(clock::now() - start).count();
        std::cout << "  " << what << ": " << frames << " UI frames in " << wall << " s, mean " << sum / frames
                  << " ms (UI thread CPU " << (thread_cpu_ms() - cpu0) / frames << " ms), worst " << worst
                  << " ms; " << motion / wall << " frames of motion per second; simulated " << last_time - t0
                  << "\n";
    };
    std::cout << "vibrogas explore --benchmark: " << explorer.state().frame.live.snapshot.size() << " disks, "
              << o.size << "\n";
    explorer.apply(explore::act::Pause{});
    measure("engine paused", 0.5 * o.benchmark);
    explorer.apply(explore::act::Play{});
    measure("engine flat out", 0.5 * o.benchmark);
    return kExitOk;
}

// The browser front-end: the explorer with its engine in its own thread, served over HTTP.
int run_serve(const ExploreOptions& o) {
    explore::ServeOptions so;
    so.listen = explore::parse_listen_address(o.serve);
    // The token before the world: a bad token file costs no waiting.
    so.token = o.token_file.empty() ? explore::new_token() : explore::token_from_file(o.token_file);
    require_writable_dir(o.out, "output");
    explore::ExplorerOptions eo;
    eo.run_path = o.run_file;
    eo.set = o.set;
    eo.mode = explore::EngineMode::Threaded;
    eo.out_dir = o.out;
    std::tie(eo.width, eo.height) = parse_frame_size(o.size);
    eo.backend = o.backend;
    explore::Explorer explorer(eo);
    return explore::serve(explorer, so, std::cout, std::cerr);
}

int run_explore(const ExploreOptions& o) {
    if (o.benchmark > 0) return run_benchmark(o);
    if (!o.token_file.empty() && o.serve.empty()) throw UsageError("--token-file goes with --serve");
    if (!o.serve.empty()) {
        if (!o.script.empty()) throw UsageError("give either --script or --serve, not both");
        return run_serve(o);
    }
    if (!(o.frame_dt > 0)) throw UsageError("--frame-dt must be a positive simulated time");
    if (o.window_capture && !o.window) throw UsageError("--window-capture goes with --window");
    if (o.window && o.script.empty())
        throw UsageError("--window shows a script's frames: give --script FILE too");
    const bool windowed = o.window || o.script.empty();
#ifndef VIBROGAS_HAS_WINDOW
    if (windowed)
        throw UsageError(
            "this vibrogas was built without window mode (libglfw3-dev was missing): give --script FILE "
            "--out "
            "DIR, or --serve [ADDR:]PORT for a browser");
#endif
    std::vector<explore::ScriptLine> lines;
    if (!o.script.empty()) lines = explore::read_script(o.script);  // every line checked before any work
    require_writable_dir(o.out, "output");
    explore::ExplorerOptions eo;
    eo.run_path = o.run_file;
    eo.set = o.set;
    eo.mode = explore::EngineMode::Lockstep;
    eo.out_dir = o.out;
    std::tie(eo.width, eo.height) = parse_frame_size(o.size);
    eo.frame_dt = o.frame_dt;
    eo.backend = o.backend;
#ifdef VIBROGAS_HAS_WINDOW
    if (windowed) {
        explore::WindowOptions wo;
        wo.script = o.script;
        wo.lines = std::move(lines);
        wo.capture = o.window_capture;
        return explore::run_window(eo, wo, std::cout, std::cerr);
    }
#endif
    explore::Explorer explorer(eo);
    return explore::run_script(explorer, o.script, lines, std::cerr);
}

#else

int run_explore(const ExploreOptions&) {
    throw UsageError("this vibrogas was built without the renderer (VIBROGAS_BUILD_RENDER=OFF)");
}

#endif

}  // namespace

void add_explore_command(CLI::App& cli, int& exit_code) {
    auto opts = std::make_shared<ExploreOptions>();
    CLI::App* sub = cli.add_subcommand(
        "explore",
        "The interactive explorer: change the physics while you watch it (a window; script mode: --script; a "
        "browser: --serve)");
    sub->add_option("runfile", opts->run_file, "run file (TOML)")->required()->check(CLI::ExistingFile);
    sub->add_option("--set", opts->set, "override a run-file key, e.g. --set particles.n=2000");
    sub->add_option("--script", opts->script, "replay this script of actions offscreen (see below)");
    sub->add_option("--out", opts->out, "folder for screenshots, movies and saved run files (default .)");
    sub->add_option("--size", opts->size,
                    "frame size WIDTHxHEIGHT (default 1280x720; the script's size changes it)");
    sub->add_option("--frame-dt", opts->frame_dt,
                    "script mode: simulated time between UI frames during `run` (default 0.5)");
    sub->add_option(
        "--benchmark", opts->benchmark,
        "draw UI frames for this many seconds with the engine running flat out; print frame times");
    sub->add_option("--backend", opts->backend, "offscreen GL: osmesa (default) or egl");
    sub->add_option(
        "--serve", opts->serve,
        "serve the explorer to a browser on [ADDR:]PORT (default address 127.0.0.1; port 0: a free "
        "one); prints the URL with its token");
    sub->add_option("--token-file", opts->token_file,
                    "with --serve: keep the access token in FILE across starts (created 0600)");
    sub->add_flag(
        "--window", opts->window,
        "with --script: show the script's frames in a window as well (the window closes at the end)");
    sub->add_flag(
        "--window-capture", opts->window_capture,
        "with --window: after each screenshot NAME also write OUT/NAME.window.png, read back from the "
        "window (for tests)");
    sub->footer(kFooter);
    sub->callback([opts, &exit_code] { exit_code = run_explore(*opts); });
}

}  // namespace vg::app
