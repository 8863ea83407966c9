#pragma once
// The explorer's engine: a Simulation (two in compare mode, advanced by the same steps of simulated
// time, so the frames of both worlds are at the same time) driven either by its own thread (a person at the
// controls: it runs at the chosen speed and never waits for the UI) or in lockstep by a script (nothing runs
// until the script says `run T`, so the same script gives the same frames).
//
// Both directions are non-blocking for the UI: commands go into a queue the engine drains at its
// next event boundary (between two advances), and the engine publishes its newest frame into a
// slot the UI takes with take(); each side holds the lock only to move a vector or swap a frame.

#include <atomic>
#include <condition_variable>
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
    void set_playing(bool playing) { playing_ = playing; }
    bool playing() const { return playing_; }
    // Simulated time per second of wall time; 0 = as fast as it goes (threaded mode).
    void set_speed(double per_second) { speed_ = per_second; }

    // The newest published frame, if one was published since the last take(). Never waits for the
    // engine's work (only for the swap of a frame under a lock).
    std::optional<EngineFrame> take();
    // Messages of commands the engine refused since the last call (threaded mode).
    std::vector<std::string> take_errors();
    // The engine thread's failure (an EngineError), rethrown on the UI's thread.
    void rethrow_failure();

    // Lockstep only: carries out the queued commands (rethrowing a refusal) and publishes a frame.
    void flush();
    // Lockstep only: flush(), then advance dt, sampling `samples` times, then publish.
    void advance(double dt, int samples);

  private:
    struct Queued {
        EngineCommand command;
        bool to_second = false;
    };
    void loop();
    void drain(bool rethrow);
    void carry_out(const Queued& q);
    void advance_worlds(double dt, int samples);
    void publish();

    EngineMode mode_;
    Simulation sim_;
    std::unique_ptr<Simulation> second_;  // compare mode's second world
    std::mutex queue_mutex_;
    std::condition_variable wake_;
    std::vector<Queued> queue_;
    std::vector<std::string> errors_;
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
