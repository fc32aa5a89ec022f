#include "ephemeris_service.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gnc::services {
namespace {

bus::ScenarioGeometry scenario_from(const config::IssConfig& config, const EphemerisOptions& options) {
  return {options.beta_deg.has_value(), options.beta_deg.value_or(0.0), config.epoch_jd_utc};
}

}  // namespace

EphemerisService::EphemerisService(runtime::ServiceRuntime& rt, const config::IssConfig& config, const EphemerisOptions& options)
    : rt_(rt), options_(options), scenario_(scenario_from(config, options)), model_(bus::make_ephemeris_model(config.orbit, scenario_)) {
  rt_.set_control_rate_hz(options_.rate_hz);  // the answers' time stamps are checked against it
  const auto& lockstep = rt_.topology();
  // Pipelining: the ephemeris does not depend on the attitude, so the clock may run `pipeline_ticks` ahead of the
  // last answered tick. Every peer still consumes tick k and the command of tick k in order, so the run is the
  // same sample for sample; only the number of ticks in flight changes.
  const auto pipeline = static_cast<std::uint64_t>(options_.pipeline_ticks);
  for (const auto& name : lockstep.lockstep_required) barrier_.add_peer(name, lockstep::PeerRole::kRequired, pipeline);
  for (const auto& name : lockstep.lockstep_optional)
    barrier_.add_peer(name, lockstep::PeerRole::kOptional,
                      pipeline + (name == "gnc-thermal-monitor" ? static_cast<std::uint64_t>(options_.thermal_lag_ticks) : 0));
  // The observers that pace the clock (the recorder): optional peers whose answer is the sim time of their health.
  for (const auto& [name, lag] : lockstep.lockstep_paced_by) barrier_.add_peer(name, lockstep::PeerRole::kOptional, pipeline + lag);
  if (!lockstep.lockstep_paced_by.empty())
    pacing_reader_ = rt_.unjudged_reader<gnc::ServiceHealth, gnc::ServiceHealthPubSubType>(
        bus::kSystemHealth, [this](const gnc::ServiceHealth& h, const bus::fdds::SampleInfo& info) { on_pacing_health(h, info); },
        [](const bus::fdds::SampleInfo&) {}, 0, [this](const bus::LivelinessChange& c) { on_pacing_liveliness(c); });
  if (const auto& saved = rt_.restored_state()) {
    const auto last = saved->at("last_published_tick");
    if (!last.is_null()) barrier_.resume_after(last.get<std::uint64_t>());
    options_.time_scale = saved->at("time_scale").get<double>();
    seq_ = saved->at("seq").get<std::uint64_t>();
    rt_.counters().restored = true;
    rt_.log().info("resuming after tick " + (last.is_null() ? std::string("none") : std::to_string(last.get<std::uint64_t>())) +
                   ", time scale " + std::to_string(options_.time_scale));
  } else if (const auto first = static_cast<std::uint64_t>(std::llround(options_.start_t_s * options_.rate_hz)); first > 0) {
    barrier_.resume_after(first - 1);  // as if the ticks before the start had been flown: none is awaited
  }
  state_writer_ = rt_.writer<gnc::EphemerisState, gnc::EphemerisStatePubSubType>(bus::kEphemerisState);
  const auto answers = [this](const char* peer) {
    return [this, peer](const auto& sample) { on_answer(peer, sample.header().stamp().tick()); };
  };
  const auto liveliness = [this](const char* peer) {
    return [this, peer](const bus::LivelinessChange& c) { on_liveliness(peer, c); };
  };
  attitude_reader_ = rt_.reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(bus::kAttitudeState, answers("gnc-actuator-sim"),
                                                                                    liveliness("gnc-actuator-sim"));
  thermal_reader_ = rt_.reader<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>(bus::kThermalStatus, answers("gnc-thermal-monitor"),
                                                                                  liveliness("gnc-thermal-monitor"));
  command_reader_ = rt_.reader<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>(
      bus::kAttitudeCommand, answers("gnc-attitude-planner"), liveliness("gnc-attitude-planner"));
  rt_.on_ground_commands({gnc::GROUND_SET_TIME_SCALE}, [this](const gnc::GroundCommand& c) { on_ground_command(c); });
}

nlohmann::json EphemerisService::snapshot() const {
  const auto last = barrier_.last_published();
  return {{"last_published_tick", last ? nlohmann::json(*last) : nlohmann::json()}, {"time_scale", options_.time_scale}, {"seq", seq_}};
}

void EphemerisService::on_ground_command(const gnc::GroundCommand& c) {
  const std::string id = c.command_id().to_string();
  const double s = c.time_scale();
  if (!std::isfinite(s) || s < 0.0 || s > 10000.0 || (s > 0.0 && s < 0.01)) {
    ++rt_.counters().commands_rejected;
    rt_.ack(id, gnc::ACK_REJECTED, "time scale must be 0 (lockstep) or within [0.01, 10000]");
    return;
  }
  ++rt_.counters().commands_accepted;
  rt_.ack(id, gnc::ACK_ACCEPTED);
  std::ostringstream msg;
  msg << "time scale " << options_.time_scale << " -> " << s;
  rt_.log().info(msg.str());
  options_.time_scale = s;
  next_paced_ = std::chrono::steady_clock::now();
  rt_.checkpoint(snapshot());
  rt_.ack(id, gnc::ACK_COMPLETED);
}

bool EphemerisService::finished() const {
  return options_.duration_s > 0.0 && static_cast<double>(barrier_.next_tick()) / options_.rate_hz > options_.duration_s;
}

void EphemerisService::on_answer(const std::string& peer, std::uint64_t tick) {
  barrier_.on_answer(peer, tick);
  publish_ready_ticks();
}

// Lockstep: every tick the barrier allows now (one in strict lockstep, up to the pipeline depth otherwise).
void EphemerisService::publish_ready_ticks() {
  while (clock_running_ && options_.time_scale == 0.0 && !finished() && barrier_.ready()) publish_tick();
}

void EphemerisService::on_liveliness(const std::string& peer, const bus::LivelinessChange& change) {
  barrier_.on_liveliness(peer, change.alive_count, change.alive_count_change);
  if (change.alive_count == 0) rt_.log().warn(peer + " lost liveliness: not waited for until it answers again");
  publish_ready_ticks();
}

void EphemerisService::on_pacing_health(const gnc::ServiceHealth& h, const bus::fdds::SampleInfo& info) {
  const std::string name = h.service().to_string();
  if (!rt_.topology().lockstep_paced_by.contains(name)) return;
  // Only the observer itself speaks for its progress (secured: by its authenticated name).
  if (const auto* auth = rt_.bus().peer_authentication(); auth && auth->name_of(info.sample_identity.writer_guid().guidPrefix) != name)
    return;
  const auto key = bus::writer_key(info.publication_handle);
  if (auto& known = pacing_writer_[name]; known != key) {
    known = key;  // a new process (a restart): synced again by its first answer
    barrier_.on_liveliness(name, 1, 1);
  }
  const double t = h.last_tick_t_s();
  if (h.header().stamp().tick() == 0 || !std::isfinite(t) || t < 0.0) return;  // not recording the clock yet
  barrier_.on_answer(name, static_cast<std::uint64_t>(std::llround(t * options_.rate_hz)));
  publish_ready_ticks();
}

void EphemerisService::on_pacing_liveliness(const bus::LivelinessChange& change) {
  if (change.alive_count_change >= 0) return;
  for (auto& [name, key] : pacing_writer_)
    if (key != 0 && key == change.last_writer_key) {
      key = 0;
      barrier_.on_liveliness(name, 0, -1);
      rt_.log().warn(name + " lost liveliness: the clock no longer waits for its progress");
    }
  publish_ready_ticks();
}

void EphemerisService::publish_tick() {
  if (holding_for_lost_) rt_.log().info("lockstep: the required peer answered again; clock released");
  holding_for_lost_ = false;
  const std::uint64_t k = barrier_.next_tick();
  const double t = static_cast<double>(k) / options_.rate_hz;
  if (!events_cache_ || t >= events_cache_->next_noon_t_s) events_cache_ = model_.orbit_events(t);
  gnc::EphemerisState msg = bus::to_wire(model_.at(t), *events_cache_);
  msg.header(bus::make_header(rt_.name(), ++seq_, t, k));
  msg.time_scale(options_.time_scale);
  msg.control_rate_hz(options_.rate_hz);
  msg.synthetic_geometry(scenario_.synthetic);
  msg.synthetic_beta_deg(scenario_.beta_deg);
  msg.epoch_jd_utc(scenario_.epoch_jd_utc);
  barrier_.published(k, std::chrono::steady_clock::now());
  if (state_writer_->write(msg)) ++rt_.counters().samples_out; else ++rt_.counters().errors;
  // After writing: a crash in between makes the restarted clock publish tick k again, the same sample (every
  // service answers a repeated tick again), never skip one.
  rt_.checkpoint(snapshot());
  ++rt_.counters().ticks;
  rt_.set_sim_time(t);
}

void EphemerisService::tick_loop() {
  using clock = std::chrono::steady_clock;
  if (!clock_running_ || finished()) return;
  if (options_.time_scale == 0.0) {
    const auto timeout = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(options_.lockstep_timeout_s));
    if (barrier_.ready()) {
      publish_ready_ticks();
    } else if (barrier_.timed_out(clock::now(), timeout) && barrier_.awaiting_lost_required_peer()) {
      if (!holding_for_lost_) rt_.log().warn("lockstep: holding the clock while a required peer is LOST (" + barrier_.describe_wait() + ")");
      holding_for_lost_ = true;
    } else if (barrier_.timed_out(clock::now(), timeout)) {
      std::ostringstream msg;
      msg << "lockstep: unanswered for " << options_.lockstep_timeout_s << " s (" << barrier_.describe_wait() << "); moving on";
      rt_.log().warn(msg.str());
      ++rt_.counters().errors;
      publish_tick();
    }
  } else if (clock::now() >= next_paced_) {
    publish_tick();
    next_paced_ += std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / (options_.rate_hz * options_.time_scale)));
    if (next_paced_ < clock::now() - std::chrono::seconds(1)) next_paced_ = clock::now();  // do not burst after a stall
  }
}

bool EphemerisService::start_readers_matched() {
  if (options_.wait_for_readers <= 0) return true;
  if (state_writer_->matched() < options_.wait_for_readers) return false;
  // Secured, the lockstep peers themselves must have matched: a reader of another participant (the recorder, which
  // starts first) counted among the N would let tick 0 go out before a peer's reader matched, and a peer that joins
  // that late misses ticks its reader never gets back (the history is 50 ticks, the clock runs ahead).
  const auto& topology = rt_.topology();
  std::set<std::string> names(topology.lockstep_required.begin(), topology.lockstep_required.end());
  names.insert(topology.lockstep_optional.begin(), topology.lockstep_optional.end());
  // The observers (recorder, console) only once they are on the bus: the launcher starts the recorder first so that
  // tick 0 is recorded, and an observer that is not running (a console that could not bind its port) must not
  // keep the clock from starting.
  if (!rt_.bus().peer_authentication()) {
    // Insecure, nobody can be told apart and an observer may or may not run: the lockstep peers' count, then one
    // second without a new reader (an observer the launcher started first has matched by then).
    const auto count = std::max(static_cast<std::size_t>(options_.wait_for_readers), names.size());
    const int matched = state_writer_->matched();
    const auto now = std::chrono::steady_clock::now();
    if (matched != start_matched_) start_matched_ = matched, start_matched_since_ = now;
    const bool settled = !options_.wait_for_observers || now - start_matched_since_ >= std::chrono::seconds(1);
    return static_cast<std::size_t>(matched) >= count && settled;
  }
  if (options_.wait_for_observers) names = bus::readers_to_wait_for(rt_.bus(), names, rt_.observers_of(std::string(bus::kEphemerisState.name)));
  const auto count = std::max(static_cast<std::size_t>(options_.wait_for_readers), names.size());
  return bus::readers_matched(rt_.bus(), *state_writer_, names, count);
}

int EphemerisService::run() {
  using clock = std::chrono::steady_clock;
  {
    std::ostringstream msg;
    msg << "domain " << rt_.bus().domain_id() << ", " << options_.rate_hz << " Hz, time scale " << options_.time_scale
        << (options_.time_scale == 0.0 ? " (lockstep)" : "") << ", beta at t=0 " << math::rad_to_deg(model_.beta_rad(0.0))
        << " deg, next tick at t=" << static_cast<double>(barrier_.next_tick()) / options_.rate_hz << " s; waiting for " << options_.wait_for_readers << " ephemeris/state readers";
    rt_.log().info(msg.str());
  }
  const auto start_deadline = clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(options_.start_timeout_s));
  // Start-up: wait for the readers, then let the other services finish matching among themselves (discovery is
  // not instant), then run the clock. All of it inside the runtime's loop, so liveliness and health go on.
  enum class Phase { kReaders, kSettle, kRunning } phase = Phase::kReaders;
  clock::time_point settle_until{};
  runtime::ServiceRuntime::Loop loop;
  loop.after_events = [&] {
    if (phase == Phase::kReaders) {
      const bool timeout = clock::now() > start_deadline;
      if (!start_readers_matched() && !timeout) return;
      if (timeout) rt_.log().warn("start timeout: ticking with " + std::to_string(state_writer_->matched()) + " readers");
      phase = Phase::kSettle;
      settle_until = clock::now() + std::chrono::milliseconds(500);
      return;
    }
    if (phase == Phase::kSettle) {
      if (clock::now() < settle_until) return;
      phase = Phase::kRunning;
      rt_.log().info("clock running");
      clock_running_ = true;  // from now on the answer that completes a lockstep tick publishes the next one at once
      next_paced_ = clock::now();
    }
    tick_loop();
  };
  loop.wait = [&] {
    if (phase != Phase::kRunning) return std::chrono::milliseconds(20);
    return std::chrono::milliseconds(options_.time_scale == 0.0 ? 2 : 1);
  };
  loop.state = [&] { return phase == Phase::kRunning ? std::string("RUNNING") : std::string("STARTING"); };
  loop.detail = [&] {
    if (phase != Phase::kRunning) return std::string("waiting for subscribers");
    return std::string(options_.time_scale == 0.0 ? "lockstep" : "paced") + "; " + barrier_.describe_wait();
  };
  const int code = rt_.run(loop);
  clock_running_ = false;
  return code;
}

}  // namespace gnc::services
