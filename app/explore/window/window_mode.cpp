#include "app/explore/window/window_mode.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <ostream>

#include "app/cli_errors.hpp"
#include "app/explore/window/glfw_window.hpp"
#include "app/stop_signal.hpp"
#include "render/output/png_io.hpp"

namespace vg::app::explore {
namespace {

using clock = std::chrono::steady_clock;

// The window was closed while a script ran: the script stops there.
struct WindowClosed {};

int finish_recording(Explorer& explorer, std::ostream& err) {
    if (explorer.state().recording.empty()) return kExitOk;
    try {
        explorer.apply(act::RecordStop{});
        err << "vibrogas: " << explorer.state().message << "\n";
        return kExitOk;
    } catch (const std::exception& e) {
        print_error(std::string("finishing the recording: ") + e.what(), err);
        return kExitRunFailed;
    }
}

}  // namespace

int run_window(ExplorerOptions eo, const WindowOptions& wo, std::ostream& out, std::ostream& err) {
    const bool scripted = !wo.script.empty();
    eo.mode = scripted ? EngineMode::Lockstep : EngineMode::Threaded;
    std::unique_ptr<Window> owned;
    try {
        owned = std::make_unique<Window>(eo.width, eo.height, "vibrogas explore " + eo.run_path);
    } catch (const render::RenderUnavailable& e) {
        throw UsageError(std::string("explore: cannot open a window: ") + e.what() +
                         "; give --script FILE --out DIR (offscreen) or --serve PORT (a browser)");
    }
    Window& window = *owned;
    Explorer explorer(eo, std::move(owned));  // draws with the window's context
    render::Image shown;
    explorer.set_frame_hook([&] {
        const ExplorerState& s = explorer.state();
        window.set_frame_size(s.width, s.height);
        const auto [w, h] = window.framebuffer_size();
        explorer.present(w, h);
        if (wo.capture) Explorer::read_presented(w, h, shown);
        window.swap();
        if (scripted) {
            // A script's frames must not depend on where a person moves the mouse: the window
            // only shows them (its events are still handled, so it can be closed).
            window.poll();
            while (!window.input().empty()) window.input().pop();
            if (window.close_requested()) throw WindowClosed{};
        }
    });
    out << "explore: window open (" << eo.width << "x" << eo.height << ")" << std::endl;

    if (scripted) {
        auto after = [&](const Action& a) {
            const auto* shot = std::get_if<act::Screenshot>(&a);
            if (!shot || !wo.capture) return;
            render::write_png((std::filesystem::path(eo.out_dir) / (shot->name + ".window.png")).string(),
                              shown, 6);
        };
        int status = kExitOk;
        try {
            status = run_script(explorer, wo.script, wo.lines, err, after);
        } catch (const WindowClosed&) {
            err << "vibrogas: the window was closed; the script stopped\n";
        }
        const int finished = finish_recording(explorer, err);
        return status != kExitOk ? status : finished;
    }

    // A world that stops (an inelastic collapse...) keeps the window: the panel says why, and so does this.
    explorer.set_stop_hook([&](const WorldStop& w) { err << "vibrogas: " << stop_notice(w) << "\n"; });
    const StopSignal stop;
    const auto period =
        std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / wo.fps));
    auto next = clock::now();
    int status = kExitOk;
    try {
        while (!stop.requested() && !window.close_requested()) {
            // Input is drawn at once (a click is two frames); otherwise a frame every period.
            const double wait = std::chrono::duration<double>(next - clock::now()).count();
            window.poll(window.input().empty() && wait > 0 ? wait : 0.0);
            if (!window.input().empty() || clock::now() >= next) {
                if (!window.input().empty() && !explorer.input_pending())
                    explorer.queue_input(window.input().pop());
                try {
                    explorer.draw_frame();
                } catch (const ActionError& e) {
                    err << "vibrogas: " << e.message << "\n";  // a widget's request refused; the UI goes on
                }
                next = std::max(next + period, clock::now());
            }
        }
    } catch (const std::exception& e) {
        print_error(e.what(), err);
        status = kExitRunFailed;
    }
    const int finished = finish_recording(explorer, err);
    if (status == kExitOk && stop.requested()) return 128 + stop.signal();
    return status != kExitOk ? status : finished;
}

}  // namespace vg::app::explore
