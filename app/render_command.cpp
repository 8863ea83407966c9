// `vibrogas render RUNFILE.toml`: runs the simulation of a run file on an engine thread and renders
// it offscreen (OSMesa) into DIR/final.png, optionally every frame (DIR/frames/000000.png, ...) and a
// movie (H.264 MP4, VP9 WebM or GIF by the file's extension). The picture shows the box, a colour
// bar and live plots: running averages of the profiles and distributions since the first frame.
//
// Timing: frame k shows simulated time start + k * frame_dt; the movie has round(fps * duration)
// frames, so --fps 30 --duration 20 is exactly 600 frames whatever the simulation costs.
// Bad input (unknown colour mode, impossible size, unwritable output, no renderer) is one line on
// stderr and exit code 2; outputs are written under temporary names and renamed when complete.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/interruptible_advance.hpp"
#include "app/make_world.hpp"
#include "app/output_files.hpp"
#include "app/run_file.hpp"
#include "app/staged_folder.hpp"
#include "app/stop_signal.hpp"

#ifdef VIBROGAS_HAS_RENDER
#include "app/live_observables.hpp"
#include "engine/world.hpp"
#include "render/draw/colour_modes.hpp"
#include "render/draw/obs_plots.hpp"
#include "render/draw/renderer.hpp"
#include "render/gl/embedded_files.hpp"
#include "render/gl/gl_context.hpp"
#include "render/output/movie_sink.hpp"
#include "render/output/png_io.hpp"
#include "render/output/png_sink.hpp"
#include "render/stream/frame_stream.hpp"
#endif

namespace vg::app {
namespace {

struct RenderOptions {
    std::string run_file;
    std::vector<std::string> set;
    std::string out;  // empty = the run file's [output] dir
    bool frames = false;
    std::string movie;
    int fps = 30;
    std::string size = "1280x720";
    std::string colour = "species";  // --color
    double frame_dt = 0.1;
    double duration = 10.0;
    double start = 0.0;
    std::optional<int> quality;  // unset = the codec's default
    bool arrows = false;
    int trail = 0;
    bool no_plots = false;
    bool drop_frames = false;
    int queue = 4;
    std::string backend = "osmesa";
};

#ifdef VIBROGAS_HAS_RENDER

namespace fs = std::filesystem;

std::pair<int, int> parse_size(const std::string& text) {
    // Digits, 'x', digits (at most 5 each, so no overflow).
    const auto x = text.find('x');
    auto digits = [](const std::string& t) {
        return !t.empty() && t.size() <= 5 && t.find_first_not_of("0123456789") == std::string::npos;
    };
    if (x == std::string::npos || !digits(text.substr(0, x)) || !digits(text.substr(x + 1))) {
        throw UsageError("--size must be WIDTHxHEIGHT in pixels (e.g. 1280x720), got '" + text + "'");
    }
    const int w = std::stoi(text.substr(0, x)), h = std::stoi(text.substr(x + 1));
    if (w < render::kMinFrameSide || h < render::kMinFrameSide || w > render::kMaxFrameSide ||
        h > render::kMaxFrameSide) {
        throw UsageError("--size " + text + " is impossible: each side must be " +
                         std::to_string(render::kMinFrameSide) + ".." +
                         std::to_string(render::kMaxFrameSide) + " pixels");
    }
    return {w, h};
}

// The header's parameter list (N, box and walls are drawn from the snapshot itself).
std::string key_parameters(const WorldDef& d) {
    char buf[160];
    const double alpha = d.alpha.empty() ? d.alpha_all : d.alpha.front();
    std::snprintf(buf, sizeof buf, "eta0 = %.3g   %s = %.3g   seed = %llu", packing_fraction(d),
                  d.species.size() > 1 ? "alpha_11" : "alpha", alpha,
                  static_cast<unsigned long long>(d.seed));
    return buf;
}

int run_render(const RenderOptions& o) {
    const auto wall_start = std::chrono::steady_clock::now();
    // --- Everything the user can get wrong is checked before any work.
    const RunFile run = load_run_file(o.run_file, o.set);
    const auto mode = render::parse_colour_mode(o.colour);
    if (!mode) {
        throw UsageError("unknown colour mode '" + o.colour + "' for --color (choose from " +
                         std::string(render::kColourModeNames) + ")");
    }
    const auto [width, height] = parse_size(o.size);
    if (!(o.frame_dt > 0) || !std::isfinite(o.frame_dt))
        throw UsageError("--frame-dt must be a positive time");
    if (!(o.duration > 0) || !std::isfinite(o.duration))
        throw UsageError("--duration must be positive (seconds of video)");
    if (o.fps < 1 || o.fps > 240) throw UsageError("--fps must be 1..240, got " + std::to_string(o.fps));
    if (!(o.start >= 0) || !std::isfinite(o.start)) throw UsageError("--start must be a time >= 0");
    if (o.trail < 0 || o.trail > 64) throw UsageError("--trail must be 0..64 frames");
    if (o.queue < 1 || o.queue > 256) throw UsageError("--queue must be 1..256 frames");
    const auto frame_count = static_cast<std::uint64_t>(std::llround(o.fps * o.duration));
    if (frame_count < 1) throw UsageError("--fps x --duration gives no frame");
    constexpr int kSamplesPerFrame = 4;
    {
        // The engine is sampled kSamplesPerFrame times per frame: those times must stay distinct
        // doubles up to the last frame.
        const double t_end = o.start + static_cast<double>(frame_count) * o.frame_dt;
        const double ulp = std::nextafter(t_end, HUGE_VAL) - t_end;
        if (!(o.frame_dt / kSamplesPerFrame > 8.0 * ulp)) {
            throw UsageError("--frame-dt " + std::to_string(o.frame_dt) +
                             " is below the time resolution at t = " + std::to_string(t_end) +
                             "; raise --frame-dt or lower --start");
        }
    }

    const fs::path out_dir = o.out.empty() ? fs::path(run.output.dir) : fs::path(o.out);
    require_writable_dir(out_dir, "output");
    if (fs::is_directory(out_dir / "final.png")) {
        throw UsageError((out_dir / "final.png").string() +
                         " is a folder; move it away or choose another --out");
    }
    if (o.frames && fs::exists(out_dir / "frames") && !fs::is_directory(out_dir / "frames")) {
        throw UsageError((out_dir / "frames").string() +
                         " is a file, not a folder; move it away or choose another --out");
    }
    std::optional<render::MovieOptions> movie;
    if (!o.movie.empty()) {
        const auto format = render::movie_format_for(o.movie);
        if (!format) throw UsageError("--movie " + o.movie + ": the name must end in .mp4, .webm or .gif");
        movie = render::MovieOptions{};
        movie->format = *format;
        movie->width = width;
        movie->height = height;
        movie->fps = o.fps;
        movie->quality = o.quality;
        if (const std::string problem = render::check_movie_options(*movie); !problem.empty()) {
            throw UsageError("--movie: " + problem);
        }
        const fs::path path = fs::absolute(o.movie);
        if (fs::is_directory(path)) throw UsageError("--movie " + o.movie + " is a folder; give a file name");
        const fs::path parent = path.parent_path();
        if (!fs::is_directory(parent))
            throw UsageError("--movie " + o.movie + ": folder " + parent.string() + " does not exist");
        require_writable_dir(parent, "movie");
    }

    // --- The renderer (GL context on this thread).
    const auto backend = render::parse_gl_backend(o.backend);
    if (!backend) throw UsageError("unknown --backend '" + o.backend + "' (choose osmesa or egl)");
    std::unique_ptr<render::GlContext> context;
    try {
        context = render::create_context(*backend);
        render::activate(*context);
    } catch (const render::RenderUnavailable& e) {
        throw UsageError(std::string("no offscreen renderer: ") + e.what());
    }
    render::RendererOptions scene;
    scene.width = width;
    scene.height = height;
    scene.colour = *mode;
    scene.arrows = o.arrows;
    scene.trail = o.trail;
    // The shaders are built here: a VIBROGAS_SHADER_DIR the user set to a wrong place is bad input.
    std::optional<render::Renderer> renderer_slot;
    try {
        renderer_slot.emplace(scene);
    } catch (const render::ShaderDirError& e) {
        throw UsageError(e.what());
    }
    render::Renderer& renderer = *renderer_slot;

    std::unique_ptr<render::MovieSink> movie_sink;
    if (movie) movie_sink = std::make_unique<render::MovieSink>(o.movie, *movie);
    std::optional<StagedFolder> frames_dir;
    if (o.frames) frames_dir.emplace(out_dir / "frames");
    std::unique_ptr<render::PngSequenceSink> png_sink;
    if (o.frames) png_sink = std::make_unique<render::PngSequenceSink>(frames_dir->path().string());

    // --- The engine thread: advance, sample the live observables, hand over one frame per tick.
    World world = make_world(run.world);
    const std::string parameters = key_parameters(world.definition());
    std::unique_ptr<LiveObservables> live;
    const bool plots = !o.no_plots;
    const StopSignal signals;  // SIGINT / SIGTERM: stop after the current frame, write nothing
    // In pieces of bounded work, so a stop is seen within a second even in a long frame interval.
    InterruptibleAdvance advance([&signals] { return signals.requested(); }, first_piece(world));
    render::FrameStream<LiveFrame> stream(
        [&](std::uint64_t k, LiveFrame& out) {
            if (k >= frame_count || signals.requested()) return false;
            const auto t0 = std::chrono::steady_clock::now();
            const std::uint64_t c0 = world.counters().collisions;
            const double t_frame = o.start + static_cast<double>(k) * o.frame_dt;
            if (k == 0) {
                if (!advance.to(world, t_frame)) return false;
                world.fill_snapshot(out.snapshot);
                if (plots) {
                    live = std::make_unique<LiveObservables>(run, world, out.snapshot);
                    world.add_observer(&live->profiles());
                    world.add_observer(&live->restitution());
                    live->sample(out.snapshot);
                }
            } else {
                for (int j = 1; j <= kSamplesPerFrame; ++j) {
                    if (!advance.to(world, t_frame - o.frame_dt + o.frame_dt * j / kSamplesPerFrame))
                        return false;
                    world.fill_snapshot(out.snapshot);
                    if (live) live->sample(out.snapshot);
                }
            }
            if (live) out.plots = live->panels(world.time());
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (k > 0 && seconds > 0) {
                out.collisions_per_second = static_cast<double>(world.counters().collisions - c0) / seconds;
            }
            return true;
        },
        static_cast<std::size_t>(o.queue),
        o.drop_frames ? render::FullQueue::Drop : render::FullQueue::Block);

    // --- The renderer loop on this thread; the sinks encode on their own threads.
    render::Image image;
    std::uint64_t rendered = 0;  // frames drawn
    std::uint64_t written = 0;   // frames handed to the sinks (dropped ones repeat the frame before)
    double last_rate = -1.0;
    double last_time = 0.0;
    const bool progress = ::isatty(STDERR_FILENO) == 1;
    auto clear_progress = [&] {
        if (progress) std::cerr << "\r\033[K" << std::flush;
    };
    auto last_progress = std::chrono::steady_clock::now();
    auto to_sinks = [&] {
        if (movie_sink) movie_sink->push(image);
        if (png_sink) png_sink->push(image);
        ++written;
    };
    try {
        while (auto item = stream.next()) {
            const LiveFrame& frame = item->frame;
            if (progress &&
                std::chrono::steady_clock::now() - last_progress > std::chrono::milliseconds(500)) {
                last_progress = std::chrono::steady_clock::now();
                std::cerr << "\rvibrogas render: frame " << rendered << " / " << frame_count << std::flush;
            }
            // Frames dropped on the way (--drop-frames) are filled with the frame before them, so the
            // movie keeps fps x duration frames and its timing.
            while (rendered > 0 && written < item->index) to_sinks();
            if (frame.collisions_per_second >= 0) last_rate = frame.collisions_per_second;
            render::FrameInfo info{last_rate, parameters};
            renderer.render(frame.snapshot, info, frame.plots, image);
            to_sinks();
            last_time = frame.snapshot.time;
            ++rendered;
        }
    } catch (const std::exception& e) {
        clear_progress();
        throw std::runtime_error(std::string(e.what()) +
                                 " (render stopped: no movie, frames or final.png written; "
                                 "earlier ones are unchanged)");
    }
    clear_progress();
    if (signals.requested()) {
        std::cerr << "vibrogas render: interrupted (signal " << signals.signal() << ") after " << rendered
                  << " of " << frame_count
                  << " frames; no movie, frames or final.png written, earlier ones are unchanged\n";
        return 128 + signals.signal();
    }
    if (movie_sink) movie_sink->finish();
    if (png_sink) png_sink->finish();
    if (frames_dir) frames_dir->commit();
    const std::string final_png = (out_dir / "final.png").string();
    if (rendered > 0) render::write_png(final_png, image, 6);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

    std::cout << "vibrogas render: " << rendered << " frames (t = " << o.start << " .. " << last_time << ")";
    if (stream.dropped() > 0) {
        std::cout << ", " << stream.dropped() << " dropped (full queue) and filled with the frame before";
    }
    std::cout << " in " << std::round(wall * 10) / 10 << " s\n  " << final_png << '\n';
    if (png_sink) std::cout << "  " << (out_dir / "frames").string() << "/000000.png ...\n";
    if (movie_sink) {
        std::cout << "  " << o.movie << " (" << movie_sink->frames_encoded() << " frames, " << o.fps
                  << " fps)\n";
    }
    return kExitOk;
}

#else

int run_render(const RenderOptions&) {
    throw UsageError("this vibrogas was built without the renderer (VIBROGAS_BUILD_RENDER=OFF)");
}

#endif

}  // namespace

void add_render_command(CLI::App& cli, int& exit_code) {
    auto opts = std::make_shared<RenderOptions>();
    CLI::App* sub = cli.add_subcommand(
        "render",
        "Run a run file and render it offscreen: DIR/final.png, optionally every frame and a movie");
    sub->add_option("runfile", opts->run_file, "run file (TOML)")->required();
    sub->add_option("--set", opts->set, "override a run-file key, e.g. --set walls.bottom.kind=thermal");
    sub->add_option("--out", opts->out, "output folder (default: the run file's [output] dir)");
    sub->add_flag("--frames", opts->frames, "also write every frame as DIR/frames/000000.png, ...");
    sub->add_option("--movie", opts->movie, "movie file: .mp4 (H.264, default codec), .webm (VP9) or .gif");
    sub->add_option("--fps", opts->fps, "movie frames per second (default 30)");
    sub->add_option("--size", opts->size, "frame size WIDTHxHEIGHT (default 1280x720)");
    sub->add_option("--color", opts->colour,
                    "disk colours: species, temperature, speed, vx, spin (default species)");
    sub->add_option("--frame-dt", opts->frame_dt, "simulated time between frames (default 0.1)");
    sub->add_option("--duration", opts->duration,
                    "length of the video in seconds: fps x duration frames (default 10)");
    sub->add_option("--start", opts->start, "simulated time of the first frame (default 0)");
    sub->add_option("--quality", opts->quality,
                    "movie constant-rate factor, lower is better, 0 = lossless (default 23 H.264, 33 VP9)");
    sub->add_flag("--arrows", opts->arrows, "draw velocity arrows");
    sub->add_option("--trail", opts->trail, "draw trails over this many past frames (default 0)");
    sub->add_flag("--no-plots", opts->no_plots, "box only: no live profile and distribution plots");
    sub->add_flag("--drop-frames", opts->drop_frames,
                  "never make the engine wait for the renderer: drop frames when the queue is full");
    sub->add_option("--queue", opts->queue, "snapshots buffered between engine and renderer (default 4)");
    sub->add_option("--backend", opts->backend, "offscreen GL: osmesa (default) or egl (Mesa surfaceless)");
    sub->callback([opts, sub, &exit_code] {
        // Given but meaningless: say so rather than fall back silently.
        if (sub->count("--out") > 0 && opts->out.empty())
            throw UsageError("--out is empty: give an output folder");
        if (sub->count("--quality") > 0 && opts->movie.empty()) {
            throw UsageError("--quality sets the movie's constant-rate factor: it needs --movie");
        }
        exit_code = run_render(*opts);
    });
}

}  // namespace vg::app
