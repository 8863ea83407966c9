#pragma once
// The explorer's engine: a Simulation (two in compare mode, advanced by the same steps of simulated
// time, so the frames of both worlds are at the same time) driven either by its own thread (a person at the
// controls: it runs at the chosen speed and never waits for the UI) or in lockstep by a script (nothing runs
// until the script says `run T`, so the same script gives the same frames).
//
// Both directions are non-blocking for the UI: commands go into a queue the engine drains at its
// next event boundary (between two advances), and the engine publishes its newest frame into a
// slot the UI takes with take(); each side holds the lock only to move a vector or swap a frame.
//
// A world the engine cannot follow (an inelastic collapse: EngineError) stops (simulation.hpp):
// threaded, the engine then advances neither world (compare mode's two stay at one time) and goes on
// answering commands; stopped() says so to the UI at once. A rebuild, or a live change (which then
// rebuilds: a World that threw is not continued), brings it back. Lockstep (a script), the stop is
// rethrown as the EngineError, and the script fails with it as before.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/explore/simulation.hpp"

namespace vg::app::explore {

enum class EngineMode { Threaded, Lockstep };

class Engine {
  public:
    Engine(const RunFile& run, EngineMode mode);
    ~Engine();
    Engine(const Engine&) = delete;
    Engine& operator=(const Engine&) = delete;

    EngineMode mode() const { return mode_; }

    // Queued; carried out at the engine's next boundary (threaded), or by the next flush/advance.
    // `to_second`: for compare mode's second world (dropped when there is none).
    void post(EngineCommand c, bool to_second = false);
    // Both worlds' commands of one change, carried out in the same boundary (a stop seen by one is
    // seen by both).
    void post_both(EngineCommand first, EngineCommand second);
    // Why the worlds do not advance (an inelastic collapse...), as of the engine's last boundary;
    // nothing while a command that restarts them is queued. Safe from any thread.
    std::optional<WorldStop> stopped() const;
    void set_playing(bool playing) { playing_ = playing; }
    bool playing() const { return playing_; }
    // Simulated time per second of wall time; 0 = as fast as it goes (threaded mode).
    void set_speed(double per_second) { speed_ = per_second; }

    // The newest published frame, if one was published since the last take(). Never waits for the
    // engine's work (only for the swap of a frame under a lock).
    std::optional<EngineFrame> take();
    // Messages of commands the engine refused since the last call (threaded mode).
    std::vector<std::string> take_errors();
    // The engine thread's failure (anything but a world's stop), rethrown on the UI's thread.
    void rethrow_failure();

    // Lockstep only: carries out the queued commands (rethrowing a refusal) and publishes a frame;
    // a world stopped by them rethrows its EngineError.
    void flush();
    // Lockstep only: flush(), then advance dt, sampling `samples` times, then publish (or rethrow
    // the EngineError that stopped a world).
    void advance(double dt, int samples);

  private:
    struct Queued {
        EngineCommand command;
        bool to_second = false;
    };
    void loop();
    void drain(bool rethrow);
    void carry_out(const Queued& q, bool restart_live);
    void advance_worlds(double dt, int samples);
    std::optional<WorldStop> world_stop() const;  // engine thread: either world's stop
    void note_stop(int restarts_done);            // engine thread: stop_ for stopped()
    void publish();
    void throw_if_stopped() const;  // lockstep

    EngineMode mode_;
    Simulation sim_;
    std::unique_ptr<Simulation> second_;  // compare mode's second world
    mutable std::mutex queue_mutex_;
    std::condition_variable wake_;
    std::vector<Queued> queue_;
    std::vector<std::string> errors_;
    // Under queue_mutex_: the stop as of the last boundary, and the queued commands that restart.
    std::optional<WorldStop> world_stopped_;
    int restarts_queued_ = 0;
    std::uint64_t restarts_done_ = 0;  // engine thread: restarting commands carried out (WorldStop::serial)
    std::mutex frame_mutex_;
    std::optional<EngineFrame> latest_;
    EngineFrame back_;
    std::atomic<bool> playing_{false};
    std::atomic<double> speed_{0.0};
    std::atomic<bool> stop_{false};
    std::exception_ptr failure_;
    std::atomic<bool> failed_{false};
    std::thread thread_;
};

}  // namespace vg::app::explore
