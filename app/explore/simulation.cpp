#include "app/explore/simulation.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "app/make_world.hpp"

namespace vg::app::explore {

std::string stop_notice(const WorldStop& s) {
    return "the world stopped: " + s.reason +
           "; to go on, set a parameter (a higher alpha, say: the world restarts with it) or restart";
}

double kinetic_temperature(const Snapshot& s) {
    if (s.size() == 0) return 0.0;
    double e = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) e += s.species[s.species_of[i]].mass * norm2(s.velocity[i]);
    return e / (2.0 * static_cast<double>(s.size()));
}

Simulation::Simulation(const RunFile& run) : run_(run), world_(make_world(run.world)) {
    history_ = std::make_unique<CollisionHistory>(world_.size());
    world_.add_observer(history_.get());
    energy_start_ = total_energy();
    start_window("start");
}

Simulation::~Simulation() {
    if (live_) {
        world_.remove_observer(&live_->profiles());
        world_.remove_observer(&live_->restitution());
    }
    world_.remove_observer(history_.get());
}

void Simulation::start_window(const std::string& reason) {
    if (live_) {
        world_.remove_observer(&live_->profiles());
        world_.remove_observer(&live_->restitution());
    }
    world_.fill_snapshot(scratch_);
    live_ = std::make_unique<LiveObservables>(run_, world_, scratch_);
    world_.add_observer(&live_->profiles());
    world_.add_observer(&live_->restitution());
    window_start_ = world_.time();
    window_reason_ = reason;
    samples_ = 0;
    temperature_sum_ = 0.0;
    sample();
}

void Simulation::sample() {
    world_.fill_snapshot(scratch_);
    live_->sample(scratch_);
    temperature_sum_ += kinetic_temperature(scratch_);
    ++samples_;
}

void Simulation::rebuild(const RunFile& run, const std::string& change) {
    World next = make_world(run.world);
    if (live_) {
        world_.remove_observer(&live_->profiles());
        world_.remove_observer(&live_->restitution());
        live_.reset();
    }
    world_.remove_observer(history_.get());
    log_.push_back({world_.time(), "restart" + (change.empty() ? "" : ": " + change)});
    world_ = std::move(next);
    run_ = run;
    ++world_id_;
    history_ = std::make_unique<CollisionHistory>(world_.size());
    world_.add_observer(history_.get());
    energy_start_ = total_energy();
    energy_changes_ = 0.0;
    stopped_.reset();
    if (selected_ && *selected_ >= world_.size()) selected_.reset();
    start_window("restart");
}

// The engine's failure stops the world where it happened; nothing more is asked of that World.
template <class F>
void Simulation::guarded(F&& f) {
    try {
        f();
    } catch (const EngineError& e) {
        stopped_ = WorldStop{e.what(), world_.time()};
    }
}

void Simulation::apply(const EngineCommand& c) {
    if (const auto* live = std::get_if<cmd::ApplyLive>(&c); live && stopped_) {
        rebuild(live->run, live->change + " (the world had stopped)");
    } else if (live) {
        const double before = world_.potential_energy();
        world_.set_live_parameters(live->parameters);  // validates the whole system
        energy_changes_ += world_.potential_energy() - before;
        run_ = live->run;
        log_.push_back({world_.time(), live->change});
        start_window(live->change);
    } else if (const auto* rebuild = std::get_if<cmd::Rebuild>(&c)) {
        this->rebuild(rebuild->run, rebuild->change);
    } else if (const auto* reset = std::get_if<cmd::ResetAverages>(&c)) {
        if (reset->run) run_ = *reset->run;
        if (!reset->change.empty()) log_.push_back({world_.time(), reset->change});
        start_window(reset->change.empty() ? "reset averages" : reset->change);
    } else if (const auto* select = std::get_if<cmd::SelectDisk>(&c)) {
        selected_ = select->disk;
        if (selected_ && *selected_ >= world_.size()) selected_.reset();
    } else if (const auto* step = std::get_if<cmd::Step>(&c)) {
        if (stopped_) throw std::invalid_argument("step: " + stop_notice(*stopped_));
        guarded([&] {
            switch (step->step.kind) {
                case act::StepKind::Collision:
                    world_.advance_collisions(1);
                    break;
                case act::StepKind::Event:
                    world_.advance_events(1);
                    break;
                case act::StepKind::Time:
                    world_.advance_to(world_.time() + step->step.time);
                    break;
            }
            sample();
        });
    }
}

void Simulation::advance(double dt, int samples) {
    if (stopped_) return;
    const std::uint64_t c0 = world_.counters().collisions;
    const double start = world_.time();
    guarded([&] {
        for (int j = 1; j <= samples; ++j) {
            world_.advance_to(j == samples ? start + dt : start + dt * j / samples);
            sample();
        }
    });
    if (stopped_) return;
    // Per disk per unit simulated time (2 disks a collision), over this advance: simulated time
    // only, so the same script draws the same header whatever the machine's speed.
    const auto n = static_cast<double>(world_.size());
    if (dt > 0 && n > 0)
        collision_frequency_ = 2.0 * static_cast<double>(world_.counters().collisions - c0) / (n * dt);
}

void Simulation::fill(EngineFrame& out) {
    const double t = world_.time();
    world_.fill_snapshot(out.live.snapshot);
    out.live.plots = live_->panels(t);
    out.live.collision_frequency = collision_frequency_;
    out.world_id = world_id_;
    out.window_start = window_start_;
    out.window_reason = window_reason_;
    out.window_samples = samples_;
    out.temperature = kinetic_temperature(out.live.snapshot);
    out.temperature_window =
        samples_ > 0 ? temperature_sum_ / static_cast<double>(samples_) : out.temperature;
    const Counters& c = world_.counters();
    const double account = c.energy_injected + c.energy_driven - c.energy_dissipated + energy_changes_;
    const double scale =
        std::max({c.energy_exchanged + c.energy_dissipated, std::abs(energy_start_), 1e-300});
    out.energy_residual = (total_energy() - energy_start_ - account) / scale;
    out.log = log_;
    out.definition = world_.definition();
    out.stopped = stopped_;
    out.selected.reset();
    if (selected_) {
        const Snapshot& s = out.live.snapshot;
        const std::uint32_t i = *selected_;
        DiskInfo d;
        d.index = i;
        d.species = s.species_of[i];
        d.species_name = s.species[d.species].name;
        d.position = s.position[i];
        d.velocity = s.velocity[i];
        d.omega = s.omega[i];
        const SpeciesInfo& sp = s.species[d.species];
        d.kinetic_energy = 0.5 * (sp.mass * norm2(d.velocity) + sp.inertia * d.omega * d.omega);
        d.local_temperature = std::numeric_limits<double>::quiet_NaN();
        const obs::Profiles p = live_->profiles().profiles(t);
        if (const obs::Column* col = p.find("T"); col != nullptr && !p.y.empty() && p.dy > 0) {
            const auto bin =
                static_cast<long>(std::floor((d.position.y - (p.y.front() - 0.5 * p.dy)) / p.dy));
            if (bin >= 0 && bin < static_cast<long>(col->value.size()))
                d.local_temperature = col->value[static_cast<std::size_t>(bin)];
        }
        d.collisions = history_->of(i);
        out.selected = std::move(d);
    }
}

}  // namespace vg::app::explore
