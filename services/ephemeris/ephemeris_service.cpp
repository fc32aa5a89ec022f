#include "ephemeris_service.hpp"

#include <cmath>
#include <sstream>
#include <thread>

#include "bus/convert.hpp"
#include "bus/shutdown.hpp"

namespace gnc::services {
namespace {

bus::ScenarioGeometry scenario_from(const config::IssConfig& config, const EphemerisOptions& options) {
  return {options.beta_deg.has_value(), options.beta_deg.value_or(0.0), config.epoch_jd_utc};
}

void track(LockstepPeer& peer, std::uint64_t tick) {
  peer.last_tick = peer.last_tick ? std::max(*peer.last_tick, tick) : tick;
  peer.synced = true;
}

void liveliness(LockstepPeer& peer, const bus::LivelinessChange& change) {
  peer.alive = change.alive_count;
  if (change.alive_count_change > 0) peer.synced = false;  // a (re)started peer must answer once first
}

}  // namespace

EphemerisService::EphemerisService(bus::Bus& bus, const config::IssConfig& config, const EphemerisOptions& options)
    : bus_(bus), options_(options), scenario_(scenario_from(config, options)),
      model_(bus::make_ephemeris_model(config.orbit, scenario_)) {
  health_ = std::make_unique<bus::HealthReporter>(bus_, "gnc-ephemeris");
  state_writer_ = std::make_unique<bus::Writer<gnc::EphemerisState, gnc::EphemerisStatePubSubType>>(bus_, bus::kEphemerisState);
  acks_ = std::make_unique<bus::AckPublisher>(bus_, "gnc-ephemeris");
  attitude_reader_ = std::make_unique<bus::Reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>>(
      bus_, bus::kAttitudeState,
      [this](const gnc::AttitudeState& s, const auto&) { events_.post([this, t = s.header().stamp().tick()] { on_answer(actuator_, t); }); },
      [this](const bus::LivelinessChange& c) { events_.post([this, c] { liveliness(actuator_, c); }); });
  thermal_reader_ = std::make_unique<bus::Reader<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>>(
      bus_, bus::kThermalStatus,
      [this](const gnc::ThermalStatus& s, const auto&) { events_.post([this, t = s.header().stamp().tick()] { on_answer(thermal_, t); }); },
      [this](const bus::LivelinessChange& c) { events_.post([this, c] { liveliness(thermal_, c); }); });
  command_reader_ = std::make_unique<bus::Reader<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>>(
      bus_, bus::kAttitudeCommand,
      [this](const gnc::AttitudeCommand& c, const auto&) { events_.post([this, t = c.header().stamp().tick()] { on_answer(planner_, t); }); },
      [this](const bus::LivelinessChange& c) { events_.post([this, c] { liveliness(planner_, c); }); });
  ground_reader_ = std::make_unique<bus::Reader<gnc::GroundCommand, gnc::GroundCommandPubSubType>>(
      bus_, bus::kGroundCommand, [this](const gnc::GroundCommand& c, const auto&) { events_.post([this, c] { on_ground_command(c); }); });
}

void EphemerisService::ack(const std::string& id, gnc::AckState state, const std::string& reason) {
  acks_->publish(id, state, published_tick_ ? static_cast<double>(*published_tick_) / options_.rate_hz : 0.0, reason);
}

void EphemerisService::on_ground_command(const gnc::GroundCommand& c) {
  if (c.kind() != gnc::GROUND_SET_TIME_SCALE) return;  // other commands belong to other services
  const std::string id = c.command_id().to_string();
  if (id.empty() || !seen_commands_.insert(id).second) return;  // duplicates are ignored idempotently
  ack(id, gnc::ACK_RECEIVED);
  const double s = c.time_scale();
  if (!std::isfinite(s) || s < 0.0 || s > 10000.0 || (s > 0.0 && s < 0.01)) {
    ++counters_.commands_rejected;
    ack(id, gnc::ACK_REJECTED, "time scale must be 0 (lockstep) or within [0.01, 10000]");
    return;
  }
  ++counters_.commands_accepted;
  ack(id, gnc::ACK_ACCEPTED);
  std::ostringstream msg;
  msg << "time scale " << options_.time_scale << " -> " << s;
  log_.info(msg.str());
  options_.time_scale = s;
  next_paced_ = std::chrono::steady_clock::now();
  ack(id, gnc::ACK_COMPLETED);
}

bool EphemerisService::finished() const {
  return options_.duration_s > 0.0 && static_cast<double>(next_tick_) / options_.rate_hz > options_.duration_s;
}

void EphemerisService::on_answer(LockstepPeer& peer, std::uint64_t tick) {
  track(peer, tick);
  if (clock_running_ && options_.time_scale == 0.0 && !finished() && lockstep_ready()) publish_tick();
}

bool EphemerisService::lockstep_ready() const {
  if (!published_tick_) return true;
  const std::uint64_t k = *published_tick_;
  const bool actuator_ok = actuator_.answered(k);
  const auto lag = static_cast<std::uint64_t>(options_.thermal_lag_ticks);
  const bool thermal_ok = thermal_.alive == 0 || !thermal_.synced || k < lag || thermal_.answered(k - lag);
  const bool planner_ok = planner_.alive == 0 || !planner_.synced || planner_.answered(k);
  return actuator_ok && thermal_ok && planner_ok;
}

void EphemerisService::publish_tick() {
  const std::uint64_t k = next_tick_;
  const double t = static_cast<double>(k) / options_.rate_hz;
  if (!events_cache_ || t >= events_cache_->next_noon_t_s) events_cache_ = model_.orbit_events(t);
  gnc::EphemerisState msg = bus::to_wire(model_.at(t), *events_cache_);
  msg.header(bus::make_header("gnc-ephemeris", ++seq_, t, k));
  msg.time_scale(options_.time_scale);
  msg.control_rate_hz(options_.rate_hz);
  msg.synthetic_geometry(scenario_.synthetic);
  msg.synthetic_beta_deg(scenario_.beta_deg);
  msg.epoch_jd_utc(scenario_.epoch_jd_utc);
  if (state_writer_->write(msg)) ++counters_.samples_out; else ++counters_.errors;
  published_tick_ = k;
  published_at_ = std::chrono::steady_clock::now();
  ++next_tick_;
  ++counters_.ticks;
  log_.set_sim_time(t);
}

int EphemerisService::run() {
  using clock = std::chrono::steady_clock;
  {
    std::ostringstream msg;
    msg << "domain " << bus_.domain_id() << ", " << options_.rate_hz << " Hz, time scale " << options_.time_scale
        << (options_.time_scale == 0.0 ? " (lockstep)" : "") << ", beta at t=0 " << math::rad_to_deg(model_.beta_rad(0.0))
        << " deg; waiting for " << options_.wait_for_readers << " ephemeris/state readers";
    log_.info(msg.str());
  }
  const auto start_deadline = clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(options_.start_timeout_s));
  while (!bus::shutdown_requested() && state_writer_->matched() < options_.wait_for_readers) {
    events_.run_for(std::chrono::milliseconds(20));
    health_->update("STARTING", 0.0, counters_, "waiting for subscribers");
    if (clock::now() > start_deadline) {
      log_.warn("start timeout: ticking with " + std::to_string(state_writer_->matched()) + " readers");
      break;
    }
  }
  // Let the other services finish matching among themselves (discovery is not instant).
  const auto settle = clock::now() + std::chrono::milliseconds(500);
  while (!bus::shutdown_requested() && clock::now() < settle) events_.run_for(std::chrono::milliseconds(20));
  log_.info("clock running");
  clock_running_ = true;  // from now on the answer that completes a lockstep tick publishes the next one at once

  const auto lockstep_timeout = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(options_.lockstep_timeout_s));
  next_paced_ = clock::now();
  while (!bus::shutdown_requested()) {
    if (!finished()) {
      if (options_.time_scale == 0.0) {
        if (lockstep_ready()) {
          publish_tick();
        } else if (clock::now() - published_at_ > lockstep_timeout) {
          std::ostringstream msg;
          msg << "lockstep: tick " << *published_tick_ << " unanswered for " << options_.lockstep_timeout_s << " s (actuator "
              << (actuator_.answered(*published_tick_) ? "ok" : "silent") << ", thermal " << (thermal_.answered(*published_tick_) ? "ok" : "silent")
              << ", planner " << (planner_.answered(*published_tick_) ? "ok" : "silent") << "); moving on";
          log_.warn(msg.str());
          ++counters_.errors;
          publish_tick();
        }
      } else if (clock::now() >= next_paced_) {
        publish_tick();
        next_paced_ += std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / (options_.rate_hz * options_.time_scale)));
        if (next_paced_ < clock::now() - std::chrono::seconds(1)) next_paced_ = clock::now();  // do not burst after a stall
      }
    }
    health_->update("RUNNING", published_tick_ ? static_cast<double>(*published_tick_) / options_.rate_hz : 0.0, counters_,
                    options_.time_scale == 0.0 ? "lockstep" : "paced");
    const auto wait = options_.time_scale == 0.0 ? std::chrono::milliseconds(2) : std::chrono::milliseconds(1);
    events_.run_for(wait);
  }
  clock_running_ = false;
  log_.info("shutting down");
  return 0;
}

}  // namespace gnc::services
