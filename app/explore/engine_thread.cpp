#include "app/explore/engine_thread.hpp"

#include <pthread.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "app/cli_errors.hpp"

namespace vg::app::explore {
namespace {

// A command that restarts a world: a rebuild, compare mode's, or a live change (which rebuilds a
// stopped world).
bool restarts(const EngineCommand& c) {
    return std::holds_alternative<cmd::Rebuild>(c) || std::holds_alternative<cmd::Compare>(c) ||
           std::holds_alternative<cmd::ApplyLive>(c);
}

}  // namespace

Engine::Engine(const RunFile& run, EngineMode mode) : mode_(mode), sim_(run) {
    publish();
    if (mode_ == EngineMode::Threaded)
        thread_ = std::thread([this] {
            pthread_setname_np(pthread_self(), "vg-engine");  // for the serve bench's CPU account
            loop();
        });
}

Engine::~Engine() {
    stop_ = true;
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void Engine::post(EngineCommand c, bool to_second) {
    {
        std::lock_guard lock(queue_mutex_);
        if (restarts(c)) ++restarts_queued_;
        queue_.push_back({std::move(c), to_second});
    }
    wake_.notify_all();
}

void Engine::post_both(EngineCommand first, EngineCommand second) {
    {
        std::lock_guard lock(queue_mutex_);
        restarts_queued_ += (restarts(first) ? 1 : 0) + (restarts(second) ? 1 : 0);
        queue_.push_back({std::move(first), false});
        queue_.push_back({std::move(second), true});
    }
    wake_.notify_all();
}

std::optional<WorldStop> Engine::stopped() const {
    std::lock_guard lock(queue_mutex_);
    if (restarts_queued_ > 0) return std::nullopt;
    return world_stopped_;
}

std::optional<WorldStop> Engine::world_stop() const {
    // A world stops at most once between two restarts (it does not advance until rebuilt).
    if (sim_.stopped()) {
        if (!second_) return WorldStop{sim_.stopped()->reason, sim_.stopped()->time, restarts_done_};
        return WorldStop{"world A: " + sim_.stopped()->reason, sim_.stopped()->time, restarts_done_};
    }
    if (second_ && second_->stopped())
        return WorldStop{"world B: " + second_->stopped()->reason, second_->stopped()->time, restarts_done_};
    return std::nullopt;
}

void Engine::note_stop(int restarts_done) {
    std::lock_guard lock(queue_mutex_);
    restarts_queued_ -= restarts_done;
    world_stopped_ = world_stop();
}

void Engine::throw_if_stopped() const {
    if (const auto stop = world_stop()) throw EngineError(stop->reason);
}

std::optional<EngineFrame> Engine::take() {
    std::lock_guard lock(frame_mutex_);
    std::optional<EngineFrame> out = std::move(latest_);
    latest_.reset();
    return out;
}

std::vector<std::string> Engine::take_errors() {
    std::lock_guard lock(queue_mutex_);
    return std::exchange(errors_, {});
}

void Engine::rethrow_failure() {
    if (failed_) std::rethrow_exception(failure_);
}

void Engine::carry_out(const Queued& q, bool restart_live) {
    // A live change when a world has stopped rebuilds both (compare mode's two stay at one time).
    if (const auto* live = std::get_if<cmd::ApplyLive>(&q.command); live && restart_live) {
        const cmd::Rebuild rebuild{live->run, live->change + " (the world had stopped)"};
        if (!q.to_second) sim_.apply(rebuild);
        if (q.to_second && second_) second_->apply(rebuild);
        return;
    }
    if (const auto* c = std::get_if<cmd::Compare>(&q.command)) {
        // Both built before either is replaced: a world that cannot be built changes nothing.
        std::unique_ptr<Simulation> second = c->second ? std::make_unique<Simulation>(*c->second) : nullptr;
        if (c->second) sim_.apply(cmd::Rebuild{c->first, c->change});
        second_ = std::move(second);
        return;
    }
    if (q.to_second) {
        if (second_) second_->apply(q.command);
        return;
    }
    sim_.apply(q.command);
    // A step of the first world (one event, one collision) takes the second to the same time.
    if (second_ && std::holds_alternative<cmd::Step>(q.command) && !sim_.stopped() &&
        second_->time() < sim_.time())
        second_->advance(sim_.time() - second_->time(), 1);
}

void Engine::advance_worlds(double dt, int samples) {
    if (world_stop()) return;
    sim_.advance(dt, samples);
    if (second_ && !sim_.stopped()) second_->advance(dt, samples);
}

void Engine::drain(bool rethrow) {
    std::vector<Queued> commands;
    {
        std::lock_guard lock(queue_mutex_);
        commands.swap(queue_);
    }
    int restarting = 0;
    for (const Queued& c : commands) restarting += restarts(c.command) ? 1 : 0;
    const bool restart_live = world_stop().has_value();  // one answer for the whole batch
    // A refused command (a bad value, or a world that cannot be built: the old one stays) is an
    // error for the UI, or the caller's when `rethrow`; called inside the handler, `throw;` rethrows.
    auto refused = [&](const char* why) {
        if (rethrow) throw;
        std::lock_guard lock(queue_mutex_);
        errors_.push_back(why);
    };
    try {
        for (const Queued& c : commands) {
            try {
                if (restarts(c.command)) ++restarts_done_;
                carry_out(c, restart_live);
            } catch (const std::invalid_argument& e) {
                refused(e.what());
            } catch (const UsageError& e) {
                refused(e.what());
            }
        }
    } catch (...) {
        note_stop(restarting);
        throw;
    }
    note_stop(restarting);
}

void Engine::publish() {
    if (mode_ == EngineMode::Threaded) {
        // The UI has not taken the last frame yet: filling another (snapshot, profiles, tables)
        // would only take time from the engine and the UI. The UI gets the newer state next time.
        std::lock_guard lock(frame_mutex_);
        if (latest_) return;
    }
    sim_.fill(back_);
    back_.twin.resize(second_ ? 1 : 0);
    if (second_) second_->fill(back_.twin.front());
    back_.stopped = world_stop();
    std::lock_guard lock(frame_mutex_);
    if (!latest_) latest_.emplace();
    std::swap(*latest_, back_);
}

void Engine::flush() {
    if (mode_ != EngineMode::Lockstep) throw std::logic_error("Engine::flush is for lockstep mode");
    drain(true);
    publish();
    throw_if_stopped();
}

void Engine::advance(double dt, int samples) {
    if (mode_ != EngineMode::Lockstep) throw std::logic_error("Engine::advance is for lockstep mode");
    drain(true);
    advance_worlds(dt, samples);
    note_stop(0);
    publish();
    throw_if_stopped();
}

void Engine::loop() {
    using clock = std::chrono::steady_clock;
    // As fast as it goes: chunks of simulated time tuned to take about 1/60 s of compute, so a
    // command waits at most that long and the UI gets frames at display rate.
    constexpr double kChunkSeconds = 1.0 / 60.0;
    double chunk = 0.01;
    auto last = clock::now();
    try {
        while (!stop_) {
            drain(false);
            const auto now = clock::now();
            const double wall = std::chrono::duration<double>(now - last).count();
            last = now;
            if (playing_ && !world_stop()) {
                const double speed = speed_;
                const double dt = speed > 0 ? speed * std::min(wall, 0.1) : chunk;
                if (dt > 0) {
                    const auto t0 = clock::now();
                    advance_worlds(dt, 1);
                    note_stop(0);
                    const double took = std::chrono::duration<double>(clock::now() - t0).count();
                    if (speed <= 0) chunk *= std::clamp(kChunkSeconds / std::max(took, 1e-6), 0.5, 2.0);
                }
                publish();
                // At a set speed, frames at about 60 per second of wall time.
                if (speed > 0) std::this_thread::sleep_for(std::chrono::milliseconds(15));
            } else {  // paused, or a world stopped: only commands, and the frames they change
                publish();
                std::unique_lock lock(queue_mutex_);
                wake_.wait_for(lock, std::chrono::milliseconds(30),
                               [this] { return stop_ || !queue_.empty(); });
            }
        }
    } catch (...) {
        failure_ = std::current_exception();
        failed_ = true;
    }
}

}  // namespace vg::app::explore
