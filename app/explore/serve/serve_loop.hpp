#pragma once
// The UI thread's side of `explore --serve`: answers the requests the WebServer queued (the API,
// the page's input), draws the explorer's frames and hands them to the FramePublisher (the
// encoder's thread). Frames are drawn at most `fps` times a second, but at once while input waits
// and right after a frame that took input (the frame that shows its effect), so a click reaches
// the screen in the time of a few frames' drawing, not of a few frame periods.
// Each frame carries the number of the last input message whose effect it shows: the input taken
// by the frame before it (ImGui acts on a click while drawing, the action is applied after).

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <mutex>
#include <vector>

#include "app/explore/explorer.hpp"
#include "app/explore/serve/frame_publisher.hpp"
#include "app/explore/serve/page_input.hpp"
#include "app/explore/serve/serve_mode.hpp"
#include "app/explore/serve/serve_stats.hpp"
#include "app/explore/serve/web_server.hpp"

namespace vg::app::explore {

struct ServeLoopStats {
    StageTime draw;  // Explorer::draw_frame on the UI thread (scene, ImGui, readback)
    std::uint64_t offered = 0;
    PublishStats publish;
};

class ServeLoop {
  public:
    // `err`: where a widget's refused request is said (as window mode says it).
    ServeLoop(Explorer& explorer, WebServer& server, const ServeOptions& options, std::ostream& err);
    ~ServeLoop();
    ServeLoop(const ServeLoop&) = delete;
    ServeLoop& operator=(const ServeLoop&) = delete;

    // Serves until stop() says so (checked between frames and requests).
    void run(const std::function<bool()>& stop);
    // Safe to call from any thread.
    ServeLoopStats stats() const;
    void reset_worst();  // the draw's worst wall time counts from here (any thread)

  private:
    struct PendingRun {  // a POST /action `run T`: answered when the simulated time has passed
        std::uint64_t reply_id;
        double until;
        double time;             // T
        std::uint64_t world_id;  // a restart on the way: T counts from the new world's t = 0
    };
    void handle(const ServerRequest& r);
    void frame();
    void action(const ServerRequest& r);
    void input(const std::string& text);

    Explorer& explorer_;
    WebServer& server_;
    const ServeOptions& options_;
    std::ostream& err_;
    PageInput input_;
    FramePublisher publisher_;
    std::uint32_t taken_seq_ = 0;  // the newest input message a drawn frame took
    bool answer_next_ = false;     // the last frame took input: draw the next one at once
    std::vector<PendingRun> runs_;
    mutable std::mutex stats_mutex_;
    ServeLoopStats stats_;
};

}  // namespace vg::app::explore
