#include "attitude_planner_service.hpp"

#include <cmath>
#include <sstream>

#include "bus/convert.hpp"
#include "bus/shutdown.hpp"
#include "frames/attitude_arg.hpp"

namespace gnc::services {

AttitudePlannerService::AttitudePlannerService(bus::Bus& bus, const config::IssConfig& config, const AttitudePlannerOptions& options)
    : bus_(bus), config_(config), options_(options) {
  frames::parse_attitude(options_.initial_hold);  // a bad option fails at start
  health_ = std::make_unique<bus::HealthReporter>(bus_, "gnc-attitude-planner");
  command_writer_ = std::make_unique<bus::Writer<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>>(bus_, bus::kAttitudeCommand);
  plan_writer_ = std::make_unique<bus::Writer<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>>(bus_, bus::kPlanManeuver);
  acks_ = std::make_unique<bus::AckPublisher>(bus_, "gnc-attitude-planner");
  ephemeris_reader_ = std::make_unique<bus::Reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>>(
      bus_, bus::kEphemerisState, [this](const gnc::EphemerisState& e, const auto&) { events_.post([this, e] { on_ephemeris(e); }); });
  ground_reader_ = std::make_unique<bus::Reader<gnc::GroundCommand, gnc::GroundCommandPubSubType>>(
      bus_, bus::kGroundCommand, [this](const gnc::GroundCommand& c, const auto&) { events_.post([this, c] { on_ground_command(c); }); });
}

void AttitudePlannerService::ack(const std::string& id, gnc::AckState state, const std::string& reason) {
  acks_->publish(id, state, t_now_, reason);
  if (state == gnc::ACK_REJECTED || state == gnc::ACK_FAILED) log_.warn(id + " " + (state == gnc::ACK_REJECTED ? "rejected: " : "failed: ") + reason);
}

void AttitudePlannerService::publish_plan(const maneuver::Plan& p) {
  gnc::ManeuverPlan m;
  m.header(bus::make_header("gnc-attitude-planner", ++plan_seq_, t_now_, 0));
  m.plan_id(p.request.id.substr(0, 48));
  m.algorithm(p.request.algorithm);
  m.from_attitude(p.request.from.text.substr(0, 64));
  m.to_attitude(p.request.to.text.substr(0, 64));
  m.start_t_s(p.t0_s());
  m.duration_s(p.request.duration_s);
  m.predicted_propellant_kg(p.screening.predicted_propellant_kg);
  m.eigenaxis_propellant_kg(p.screening.eigenaxis_propellant_kg);
  m.min_sunlit_avg_rate_deg_per_min(p.screening.ssv.min_forward_avg_rate_deg_per_min.value_or(-1.0));
  m.rate_ssv(p.screening.ssv.rate_ssv);
  m.max_cone_dwell_min(p.screening.ssv.max_cone_dwell_min);
  m.dwell_ssv(p.screening.ssv.dwell_ssv);
  m.screening(p.screening.verdict.substr(0, 160));
  // The IDL bound is not enforced by Fast DDS: decimate to fit it.
  const std::size_t stride = (p.samples.size() + gnc::MAX_PLAN_SAMPLES - 1) / gnc::MAX_PLAN_SAMPLES;
  for (std::size_t k = 0; k < p.samples.size(); k += std::max<std::size_t>(1, stride)) {
    const auto& s = p.samples[k];
    gnc::PlanSample ps;
    ps.t_s(s.t_s);
    ps.q_B_I(bus::to_wire(s.q_B_I));
    ps.w_B(bus::to_wire(s.w_B));
    ps.tau_B(bus::to_wire(s.tau_B));
    ps.sunlit(s.sunlit);
    m.samples().push_back(ps);
  }
  plan_writer_->write(m);
}

void AttitudePlannerService::on_ground_command(const gnc::GroundCommand& c) {
  const std::string id = c.command_id().to_string();
  const auto k = c.kind();
  if (k == gnc::GROUND_ACK_ALARM || k == gnc::GROUND_SET_TIME_SCALE) return;  // other services' commands
  if (id.empty()) return;
  if (!seen_commands_.insert(id).second) {
    log_.info("duplicate command " + id + " ignored");
    return;
  }
  ack(id, gnc::ACK_RECEIVED);
  if (!executive_) {
    before_first_tick_.push_back(c);  // decided at the first tick, when the planner knows the time
    return;
  }
  handle(c);
}

void AttitudePlannerService::handle(const gnc::GroundCommand& c) {
  const std::string id = c.command_id().to_string();
  switch (c.kind()) {
    case gnc::GROUND_MANEUVER:
      handle_maneuver(c);
      return;
    case gnc::GROUND_HOLD: {
      if (const auto err = executive_->hold(id, c.to_attitude().to_string(), t_now_)) {
        ++counters_.commands_rejected;
        ack(id, gnc::ACK_REJECTED, *err);
        return;
      }
      ++counters_.commands_accepted;
      ack(id, gnc::ACK_ACCEPTED);
      ack(id, gnc::ACK_COMPLETED, "holding");
      log_.info("hold " + (c.to_attitude().to_string().empty() ? std::string("current attitude") : c.to_attitude().to_string()));
      return;
    }
    case gnc::GROUND_ABORT: {
      const bool planning = executive_->planning().has_value();
      const auto result = executive_->abort(id, t_now_);
      if (result.index() == 1) {
        ++counters_.commands_rejected;
        ack(id, gnc::ACK_REJECTED, std::get<1>(result));
        return;
      }
      ++counters_.commands_accepted;
      ack(id, gnc::ACK_ACCEPTED);
      if (planning) worker_.cancel();  // the solve stops at its next iteration; its outcome is dropped
      ack(std::get<0>(result), gnc::ACK_ABORTED, "aborted by " + id + (planning ? " while planning; solve cancelled" : ""));
      ack(id, gnc::ACK_COMPLETED, "holding the attitude of the abort");
      log_.info("maneuver " + std::get<0>(result) + " aborted");
      return;
    }
    default:
      ++counters_.commands_rejected;
      ack(id, gnc::ACK_REJECTED, "unknown command kind " + std::to_string(static_cast<int>(c.kind())));
      return;
  }
}

void AttitudePlannerService::handle_maneuver(const gnc::GroundCommand& c) {
  const std::string id = c.command_id().to_string();
  maneuver::ManeuverRequest r{id, c.from_attitude().to_string(), c.to_attitude().to_string(), c.algorithm().to_string(),
                              c.duration_min(), c.start().to_string()};
  if (executive_->busy()) {  // one maneuver at a time: a second one while planning or flying is rejected
    ++counters_.commands_rejected;
    ack(id, gnc::ACK_REJECTED, executive_->busy_reason());
    return;
  }
  // Validation first (REJECTED), then planning (FAILED if the planner cannot produce a plan).
  maneuver::ExecutiveOptions eo;
  const auto model = bus::make_ephemeris_model(config_.orbit, scenario_);
  const bool optimal = maneuver::is_optimal(r.algorithm);
  const auto resolved = maneuver::resolve(r, executive_->current_q_B_L(), t_now_, dt_s_, model, eo.envelope,
                                          optimal ? options_.optimal.now_lead_s : 0.0);
  if (const auto* reason = std::get_if<std::string>(&resolved)) {
    ++counters_.commands_rejected;
    ack(id, gnc::ACK_REJECTED, *reason);
    return;
  }
  if (optimal) {
    start_optimal(std::get<maneuver::ResolvedRequest>(resolved), r.start == "now");
    return;
  }
  ++counters_.commands_accepted;
  ack(id, gnc::ACK_ACCEPTED);
  ack(id, gnc::ACK_PLANNING, r.algorithm);
  auto planned = executive_->plan(r, t_now_);
  if (const auto* reason = std::get_if<std::string>(&planned)) {
    ack(id, gnc::ACK_FAILED, *reason);
    return;
  }
  auto& plan = std::get<maneuver::Plan>(planned);
  publish_plan(plan);
  std::ostringstream ready;
  ready.precision(3);
  ready << "start t=" << plan.t0_s() << " s, " << plan.request.duration_s / 60.0 << " min, predicted propellant "
        << plan.screening.predicted_propellant_kg << " kg; " << plan.screening.verdict;
  ack(id, gnc::ACK_PLAN_READY, ready.str());
  log_.info("plan " + id + ": " + ready.str());
  executive_->commit(std::move(plan));
}

void AttitudePlannerService::start_optimal(const maneuver::ResolvedRequest& r, bool start_is_now) {
  auto prepared = optimal_->prepare(r, start_is_now);
  if (const auto* reason = std::get_if<std::string>(&prepared)) {
    ++counters_.commands_rejected;
    ack(r.id, gnc::ACK_REJECTED, *reason);
    return;
  }
  auto job = std::get<maneuver::OptimalJob>(std::move(prepared));
  ++counters_.commands_accepted;
  ack(r.id, gnc::ACK_ACCEPTED);
  const std::string what = optimal_->describe(job);
  ack(r.id, gnc::ACK_PLANNING, what);
  log_.info("planning " + r.id + ": " + what);
  executive_->begin_planning(r.id);
  worker_.start(r.id, [this, job = std::move(job)](const std::atomic<bool>* cancel) {
    return optimal_->run(job, [this] { return sim_now_.load(); }, cancel);
  });
}

void AttitudePlannerService::finish_optimal() {
  auto outcome = worker_.take();
  if (!outcome) return;
  if (executive_->planning() != outcome->id) return;  // aborted meanwhile
  executive_->end_planning();
  optimal_->remember(*outcome);
  std::ostringstream figures;
  figures.precision(3);
  figures << "solve " << outcome->solve_s << " s + screen " << outcome->screen_s << " s wall"
          << (outcome->warm ? " (warm)" : " (cold)");
  if (!outcome->plan) {
    ++counters_.commands_rejected;
    ack(outcome->id, gnc::ACK_REJECTED, outcome->reason);
    log_.info("plan " + outcome->id + " rejected after " + figures.str());
    return;
  }
  auto& plan = *outcome->plan;
  if (plan.t0_s() < t_now_ + dt_s_ - 1e-9) {  // the worker checked against the sim time it saw; the clock moved on
    ++counters_.commands_rejected;
    ack(outcome->id, gnc::ACK_REJECTED, "the start t=" + std::to_string(plan.t0_s()) + " s passed while the plan was screened");
    return;
  }
  publish_plan(plan);
  std::ostringstream ready;
  ready.precision(4);
  ready << "start t=" << plan.t0_s() << " s, " << plan.request.duration_s / 60.0 << " min; " << plan.screening.verdict;
  ack(outcome->id, gnc::ACK_PLAN_READY, ready.str());
  log_.info("plan " + outcome->id + ": " + ready.str() + "; " + plan.detail);
  executive_->commit(std::move(plan));
}

void AttitudePlannerService::on_ephemeris(const gnc::EphemerisState& e) {
  ++counters_.samples_in;
  t_now_ = e.header().stamp().t_s();
  sim_now_ = t_now_;
  log_.set_sim_time(t_now_);
  if (!executive_) {
    scenario_ = bus::scenario_of(e);
    dt_s_ = 1.0 / e.control_rate_hz();
    maneuver::ExecutiveOptions eo;
    eo.control_dt_s = dt_s_;
    auto oo = options_.optimal;
    oo.control_rate_hz = e.control_rate_hz();
    optimal_ = std::make_unique<maneuver::OptimalPlanner>(spacecraft::make_spacecraft_model(config_),
                                                          bus::make_ephemeris_model(config_.orbit, scenario_), config_.thermal, oo);
    executive_ = std::make_unique<maneuver::Executive>(spacecraft::make_spacecraft_model(config_),
                                                       bus::make_ephemeris_model(config_.orbit, scenario_), config_.thermal,
                                                       frames::parse_attitude(options_.initial_hold).q_B_L(),
                                                       "hold-" + options_.initial_hold, eo);
    log_.info("holding " + options_.initial_hold + " from tick " + std::to_string(e.header().stamp().tick()));
    for (const auto& c : before_first_tick_) handle(c);
    before_first_tick_.clear();
  }
  const auto tick = executive_->at_tick(t_now_);
  for (const auto& ev : tick.events) {
    if (ev.kind == maneuver::EventKind::kStarted) {
      ack(ev.id, gnc::ACK_EXECUTING);
      log_.info("maneuver " + ev.id + " executing");
    } else {
      ack(ev.id, gnc::ACK_COMPLETED);
      log_.info("maneuver " + ev.id + " completed; holding its target");
    }
  }
  const auto& ref = tick.reference;
  gnc::AttitudeCommand cmd;
  cmd.header(bus::make_header("gnc-attitude-planner", ++seq_, t_now_, e.header().stamp().tick()));
  cmd.command_id(tick.context_id.substr(0, 48));
  cmd.mode(tick.maneuvering ? gnc::COMMAND_MANEUVER : gnc::COMMAND_HOLD);
  cmd.streaming(true);
  cmd.q_B_I(bus::to_wire(ref.q_B_I));
  cmd.q_B_L(bus::to_wire(ref.q_B_L));
  cmd.w_B(bus::to_wire(ref.w_B));
  cmd.w_dot_B(bus::to_wire(ref.wdot_B));
  cmd.tau_ff_B(bus::to_wire(ref.tau_ctrl_B));
  if (command_writer_->write(cmd)) ++counters_.samples_out; else ++counters_.errors;
  ++counters_.ticks;
}

int AttitudePlannerService::run() {
  log_.info("domain " + std::to_string(bus_.domain_id()) + ", initial hold " + options_.initial_hold);
  while (!bus::shutdown_requested()) {
    events_.run_for(std::chrono::milliseconds(20));
    if (executive_) finish_optimal();
    std::string detail = "idle";
    if (executive_)
      detail = executive_->planning() ? "planning " + *executive_->planning()
               : executive_->busy()   ? "maneuver " + *executive_->busy()
                                      : "holding";
    health_->update("RUNNING", t_now_, counters_, detail);
  }
  log_.info("shutting down");
  return 0;
}

}  // namespace gnc::services
