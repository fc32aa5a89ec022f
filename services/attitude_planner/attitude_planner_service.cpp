#include "attitude_planner_service.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "bus/cdr_codec.hpp"
#include "frames/attitude_arg.hpp"

namespace gnc::services {
namespace {

nlohmann::json quat_json(const math::Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }
// An attitude target as resolved: its text may be "current" (the hold at acceptance), so the angles are kept too.
nlohmann::json target_json(const frames::AttitudeTarget& a) { return {{"text", a.text}, {"ypr_deg", {a.ypr.yaw_deg, a.ypr.pitch_deg, a.ypr.roll_deg}}}; }
frames::AttitudeTarget target_from(const nlohmann::json& j) {
  frames::AttitudeTarget a;
  a.text = j.at("text").get<std::string>();
  a.ypr.yaw_deg = j.at("ypr_deg").at(0).get<double>();
  a.ypr.pitch_deg = j.at("ypr_deg").at(1).get<double>();
  a.ypr.roll_deg = j.at("ypr_deg").at(2).get<double>();
  return a;
}
math::Quat quat_from(const nlohmann::json& j) { return math::Quat(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>(), j.at(3).get<double>()); }

}  // namespace

AttitudePlannerService::AttitudePlannerService(runtime::ServiceRuntime& rt, const config::IssConfig& config, const AttitudePlannerOptions& options)
    : rt_(rt), config_(config), options_(options) {
  command_writer_ = rt_.writer<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>(bus::kAttitudeCommand);
  plan_writer_ = rt_.writer<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>(bus::kPlanManeuver);
  // Every tick is answered, in order (ticks up to the last one answered are not: a restart's history burst). A
  // pipelined clock publishes several ticks ahead, and answering only the newest would leave the actuator to
  // extrapolate an older command: the run would depend on timing.
  ephemeris_reader_ = rt_.reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>(
      bus::kEphemerisState, [this](const gnc::EphemerisState& e) { on_ephemeris(e); });
  attitude_reader_ = rt_.latest_reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(
      bus::kAttitudeState, [this](const gnc::AttitudeState& a) { on_attitude(a); });
  rt_.on_ground_commands({gnc::GROUND_MANEUVER, gnc::GROUND_HOLD, gnc::GROUND_ABORT},
                         [this](const gnc::GroundCommand& c) { on_ground_command(c); });
}

void AttitudePlannerService::publish_plan(const maneuver::Plan& p) {
  gnc::ManeuverPlan m;
  m.header(bus::make_header(rt_.name(), ++plan_seq_, rt_.sim_time(), 0));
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
  published_plan_ = m;
  if (!plan_writer_->write(m)) ++rt_.counters().errors;
}

void AttitudePlannerService::on_ground_command(const gnc::GroundCommand& c) {
  if (!executive_) {
    before_first_tick_.push_back(c);  // decided at the first tick, when the planner knows the time
    return;
  }
  handle(c);
}

void AttitudePlannerService::handle(const gnc::GroundCommand& c) {
  switch (c.kind()) {
    case gnc::GROUND_MANEUVER: handle_maneuver(c); return;
    case gnc::GROUND_HOLD: handle_hold(c); return;
    case gnc::GROUND_ABORT: handle_abort(c); return;
    default:
      ++rt_.counters().commands_rejected;
      rt_.ack(c.command_id().to_string(), gnc::ACK_REJECTED, "unknown command kind " + std::to_string(static_cast<int>(c.kind())));
      return;
  }
}

void AttitudePlannerService::handle_hold(const gnc::GroundCommand& c) {
  const std::string id = c.command_id().to_string();
  if (const auto err = executive_->hold(id, c.to_attitude().to_string(), rt_.sim_time())) {
    ++rt_.counters().commands_rejected;
    rt_.ack(id, gnc::ACK_REJECTED, *err);
    return;
  }
  ++rt_.counters().commands_accepted;
  verdict_.reset();
  save();
  rt_.ack(id, gnc::ACK_ACCEPTED);
  rt_.ack(id, gnc::ACK_COMPLETED, "holding");
  rt_.log().info("hold " + (c.to_attitude().to_string().empty() ? std::string("current attitude") : c.to_attitude().to_string()));
}

void AttitudePlannerService::handle_abort(const gnc::GroundCommand& c) {
  const std::string id = c.command_id().to_string();
  const bool planning = executive_->planning().has_value();
  const auto result = executive_->abort(id, rt_.sim_time());
  if (result.index() == 1) {
    ++rt_.counters().commands_rejected;
    rt_.ack(id, gnc::ACK_REJECTED, std::get<1>(result));
    return;
  }
  ++rt_.counters().commands_accepted;
  if (planning) worker_.cancel();  // the solve stops at its next iteration; its outcome is dropped
  save();
  rt_.ack(id, gnc::ACK_ACCEPTED);
  rt_.ack(std::get<0>(result), gnc::ACK_ABORTED, "aborted by " + id + (planning ? " while planning; solve cancelled" : ""));
  rt_.ack(id, gnc::ACK_COMPLETED, "holding the attitude of the abort");
  rt_.log().info("maneuver " + std::get<0>(result) + " aborted");
}

void AttitudePlannerService::handle_maneuver(const gnc::GroundCommand& c) {
  const std::string id = c.command_id().to_string();
  maneuver::ManeuverRequest r{id, c.from_attitude().to_string(), c.to_attitude().to_string(), c.algorithm().to_string(),
                              c.duration_min(), c.start().to_string()};
  if (executive_->busy()) {  // one maneuver at a time: a second one while planning or flying is rejected
    ++rt_.counters().commands_rejected;
    rt_.ack(id, gnc::ACK_REJECTED, executive_->busy_reason());
    return;
  }
  // Validation first (REJECTED), then planning (FAILED if the planner cannot produce a plan).
  maneuver::ExecutiveOptions eo;
  const auto model = bus::make_ephemeris_model(config_.orbit, scenario_);
  const bool optimal = maneuver::is_optimal(r.algorithm);
  const auto resolved = maneuver::resolve(r, executive_->current_q_B_L(), rt_.sim_time(), dt_s_, model, eo.envelope,
                                          optimal ? options_.optimal.now_lead_s : 0.0);
  if (const auto* reason = std::get_if<std::string>(&resolved)) {
    ++rt_.counters().commands_rejected;
    rt_.ack(id, gnc::ACK_REJECTED, *reason);
    return;
  }
  if (optimal) {
    start_optimal(std::get<maneuver::ResolvedRequest>(resolved), r.start == "now", c.accept_ssv());
    return;
  }
  ++rt_.counters().commands_accepted;
  rt_.ack(id, gnc::ACK_ACCEPTED);
  rt_.ack(id, gnc::ACK_PLANNING, r.algorithm);
  auto planned = executive_->plan(r, rt_.sim_time());
  if (const auto* reason = std::get_if<std::string>(&planned)) {
    rt_.ack(id, gnc::ACK_FAILED, *reason);
    return;
  }
  commit(std::get<maneuver::Plan>(std::move(planned)), c.accept_ssv());
}

void AttitudePlannerService::commit(maneuver::Plan plan, bool accept_ssv) {
  const std::string id = plan.request.id;
  if (const auto refusal = maneuver::ssv_refusal(plan.screening, accept_ssv, config_.thermal)) {
    ++rt_.counters().commands_rejected;
    save();
    rt_.ack(id, gnc::ACK_REJECTED, *refusal);
    rt_.log().info("plan " + id + " not flown: " + *refusal);
    return;
  }
  publish_plan(plan);
  std::ostringstream ready;
  // Fixed notation, like every other time the tools print: a start of 11150 s is never "1.115e+04".
  ready << std::fixed << std::setprecision(1) << "start t=" << plan.t0_s() << " s, " << plan.request.duration_s / 60.0
        << " min, predicted propellant " << std::setprecision(3)
        << plan.screening.predicted_propellant_kg << " kg; " << plan.screening.verdict
        << (plan.screening.ssv.rate_ssv || plan.screening.ssv.dwell_ssv ? "; predicted SSV accepted by the command" : "");
  const std::string detail = plan.detail;
  verdict_.reset();
  executive_->commit(std::move(plan));
  save();  // the plan survives a restart from the moment it is announced
  rt_.ack(id, gnc::ACK_PLAN_READY, ready.str());
  rt_.log().info("plan " + id + ": " + ready.str() + "; " + detail);
}

void AttitudePlannerService::start_optimal(const maneuver::ResolvedRequest& r, bool start_is_now, bool accept_ssv) {
  auto prepared = optimal_->prepare(r, start_is_now);
  if (const auto* reason = std::get_if<std::string>(&prepared)) {
    ++rt_.counters().commands_rejected;
    rt_.ack(r.id, gnc::ACK_REJECTED, *reason);
    return;
  }
  auto job = std::get<maneuver::OptimalJob>(std::move(prepared));
  ++rt_.counters().commands_accepted;
  rt_.ack(r.id, gnc::ACK_ACCEPTED);
  const std::string what = optimal_->describe(job);
  executive_->begin_planning(r.id);
  planning_accepts_ssv_ = accept_ssv;
  save();
  rt_.ack(r.id, gnc::ACK_PLANNING, what);
  rt_.log().info("planning " + r.id + ": " + what);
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
  figures << "solve " << outcome->solve_s << " s + screen " << outcome->screen_s << " s wall" << (outcome->warm ? " (warm)" : " (cold)");
  if (!outcome->plan) {
    ++rt_.counters().commands_rejected;
    save();
    rt_.ack(outcome->id, gnc::ACK_REJECTED, outcome->reason);
    rt_.log().info("plan " + outcome->id + " rejected after " + figures.str());
    return;
  }
  if (outcome->plan->t0_s() < rt_.sim_time() + dt_s_ - 1e-9) {  // the worker checked against the sim time it saw; the clock moved on
    ++rt_.counters().commands_rejected;
    save();
    rt_.ack(outcome->id, gnc::ACK_REJECTED, "the start t=" + std::to_string(outcome->plan->t0_s()) + " s passed while the plan was screened");
    return;
  }
  commit(std::move(*outcome->plan), planning_accepts_ssv_);
}

void AttitudePlannerService::on_attitude(const gnc::AttitudeState& a) {
  ++rt_.counters().samples_in;
  measured_ = a;
  if (pending_failure_ && executive_) {
    const auto [id, reason] = *pending_failure_;
    fail_and_hold_measured(id, reason);
  }
  judge_completion();
}

void AttitudePlannerService::judge_completion() {
  if (!verdict_ || !measured_ || measured_->header().stamp().tick() < verdict_->tick) return;
  const auto v = *verdict_;
  verdict_.reset();
  const double error_deg = math::rad_to_deg(math::attitude_error_rad(bus::from_wire(measured_->q_B_L()), v.target_q_B_L));
  std::ostringstream why;
  why.precision(3);
  why << "measured final attitude error " << error_deg << " deg (tolerance " << options_.completion_tolerance_deg << " deg)";
  save();
  if (error_deg <= options_.completion_tolerance_deg) {
    rt_.ack(v.id, gnc::ACK_COMPLETED, why.str());
    rt_.log().info("maneuver " + v.id + " completed: " + why.str() + "; holding its target");
  } else {
    rt_.ack(v.id, gnc::ACK_FAILED, why.str());
  }
}

void AttitudePlannerService::fail_and_hold_measured(const std::string& id, const std::string& reason) {
  // Hold where the vehicle is (never slew back to an old hold). Until the first attitude/state of this process
  // arrives (it follows the first tick), the executive keeps the restored reference; then the failure is acted on.
  if (!measured_) {
    pending_failure_ = std::make_pair(id, reason);
    return;
  }
  pending_failure_.reset();
  executive_->end_and_hold(bus::from_wire(measured_->q_B_L()), rt_.sim_time(), id);
  verdict_.reset();
  save();
  rt_.ack(id, gnc::ACK_FAILED, reason + "; holding the measured attitude");
}

void AttitudePlannerService::start(const gnc::EphemerisState& e) {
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
  if (const auto& saved = rt_.restored_state()) {
    restore(*saved);
  } else {
    rt_.log().info("holding " + options_.initial_hold + " from tick " + std::to_string(e.header().stamp().tick()));
  }
  for (const auto& c : before_first_tick_) handle(c);
  before_first_tick_.clear();
}

void AttitudePlannerService::on_ephemeris(const gnc::EphemerisState& e) {
  ++rt_.counters().samples_in;
  const std::uint64_t k = e.header().stamp().tick();
  if (last_tick_ && k <= *last_tick_) {
    // The tick we answered, sent again (a restart on either side): the same answer again. Older: history.
    if (k == *last_tick_ && last_command_ && command_writer_->write(*last_command_)) ++rt_.counters().samples_out;
    return;
  }
  rt_.set_sim_time(e.header().stamp().t_s());
  sim_now_ = rt_.sim_time();
  if (!executive_) start(e);
  const auto tick = executive_->at_tick(rt_.sim_time());
  for (const auto& ev : tick.events) {
    if (ev.kind == maneuver::EventKind::kStarted) {
      save();
      rt_.ack(ev.id, gnc::ACK_EXECUTING);
      rt_.log().info("maneuver " + ev.id + " executing");
    } else {
      // The verdict waits for the measured attitude of this tick (the actuator answers it after us).
      verdict_ = PendingVerdict{ev.id, k, executive_->current_q_B_L()};
      save();
    }
  }
  const auto& ref = tick.reference;
  gnc::AttitudeCommand cmd;
  cmd.header(bus::make_header(rt_.name(), ++seq_, rt_.sim_time(), k));
  cmd.command_id(tick.context_id.substr(0, 48));
  cmd.mode(tick.maneuvering ? gnc::COMMAND_MANEUVER : gnc::COMMAND_HOLD);
  cmd.streaming(true);
  cmd.q_B_I(bus::to_wire(ref.q_B_I));
  cmd.q_B_L(bus::to_wire(ref.q_B_L));
  cmd.w_B(bus::to_wire(ref.w_B));
  cmd.w_dot_B(bus::to_wire(ref.wdot_B));
  cmd.tau_ff_B(bus::to_wire(ref.tau_ctrl_B));
  last_tick_ = k;
  last_command_ = cmd;
  if (command_writer_->write(cmd)) ++rt_.counters().samples_out; else ++rt_.counters().errors;
  ++rt_.counters().ticks;
  judge_completion();
}

void AttitudePlannerService::save() {
  if (!executive_) return;
  const auto snap = executive_->snapshot();
  nlohmann::json plan;
  if (const auto& p = executive_->plan_in_progress()) {
    nlohmann::json optimal;
    if (p->optimal) optimal = {{"thermal", p->optimal->transcription().thermal()}, {"x", p->optimal->variables()}};
    plan = {{"id", p->request.id}, {"algorithm", p->request.algorithm}, {"from", target_json(p->request.from)}, {"to", target_json(p->request.to)},
            {"t0_s", p->request.t0_s}, {"duration_s", p->request.duration_s}, {"optimal", optimal}};
  }
  nlohmann::json verdict;
  if (verdict_) verdict = {{"id", verdict_->id}, {"tick", verdict_->tick}, {"target_q_B_L", quat_json(verdict_->target_q_B_L)}};
  rt_.checkpoint({{"executive", {{"hold_q_B_L", quat_json(snap.hold_q_B_L)}, {"hold_t0_s", snap.hold_t0_s},
                                 {"context_id", snap.context_id}, {"started", snap.started}}},
                  {"plan", plan},
                  {"planning", executive_->planning() ? nlohmann::json(*executive_->planning()) : nlohmann::json()},
                  {"published_plan", published_plan_ ? nlohmann::json(bus::encode_sample<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>(*published_plan_))
                                                     : nlohmann::json()},
                  {"verdict", verdict},
                  {"seq", seq_},
                  {"plan_seq", plan_seq_}});
}

void AttitudePlannerService::restore(const nlohmann::json& s) {
  rt_.counters().restored = true;
  std::string failed_id, failure;
  try {
    const auto& ex = s.at("executive");
    maneuver::Executive::Snapshot snap{quat_from(ex.at("hold_q_B_L")), ex.at("hold_t0_s").get<double>(),
                                       ex.at("context_id").get<std::string>(), ex.at("started").get<bool>()};
    seq_ = s.at("seq").get<std::uint64_t>();
    plan_seq_ = s.at("plan_seq").get<std::uint64_t>();
    if (!s.at("published_plan").is_null())
      published_plan_ = bus::decode_sample<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>(s.at("published_plan").get<std::string>());
    if (!s.at("verdict").is_null()) {
      const auto& v = s.at("verdict");
      verdict_ = PendingVerdict{v.at("id").get<std::string>(), v.at("tick").get<std::uint64_t>(), quat_from(v.at("target_q_B_L"))};
    }
    std::optional<maneuver::Plan> plan;
    if (const auto& p = s.at("plan"); !p.is_null()) {
      maneuver::ResolvedRequest r;
      r.id = p.at("id").get<std::string>();
      r.algorithm = p.at("algorithm").get<std::string>();
      r.from = target_from(p.at("from"));
      r.to = target_from(p.at("to"));
      r.t0_s = p.at("t0_s").get<double>();
      r.duration_s = p.at("duration_s").get<double>();
      if (p.at("optimal").is_null()) {
        plan = executive_->eigenaxis_plan_for(r);
      } else {
        auto rebuilt = optimal_->rebuild(r, p.at("optimal").at("thermal").get<bool>(), p.at("optimal").at("x").get<std::vector<double>>());
        if (auto* reason = std::get_if<std::string>(&rebuilt)) {
          failed_id = r.id;
          failure = "planner restarted and could not rebuild the plan: " + *reason;
        } else {
          plan = std::get<maneuver::Plan>(std::move(rebuilt));
        }
      }
    }
    executive_->restore(snap, std::move(plan));
    if (const auto& planning = s.at("planning"); !planning.is_null()) {
      failed_id = planning.get<std::string>();
      failure = "planner restarted while planning: the solve was lost (send the maneuver again)";
    }
    if (published_plan_ && plan_writer_->write(*published_plan_)) rt_.log().info("plan " + published_plan_->plan_id().to_string() + " republished");
    rt_.log().info("resumed: " + std::string(executive_->busy() ? "maneuver " + *executive_->busy() : "holding " + snap.context_id));
  } catch (const std::exception& err) {
    ++rt_.counters().errors;
    rt_.log().error(std::string("checkpoint unusable (") + err.what() + "); holding the measured attitude");
    failed_id = s.contains("plan") && s.at("plan").is_object() && s.at("plan").contains("id") ? s.at("plan").at("id").get<std::string>()
                                                                                         : std::string("restart");
    failure = std::string("checkpoint unusable: ") + err.what();
  }
  if (!failed_id.empty()) fail_and_hold_measured(failed_id, failure);
}

int AttitudePlannerService::run() {
  rt_.log().info("domain " + std::to_string(rt_.bus().domain_id()) + ", initial hold " + options_.initial_hold);
  runtime::ServiceRuntime::Loop loop;
  loop.after_events = [this] {
    if (executive_) finish_optimal();
  };
  loop.detail = [this] {
    if (!executive_) return std::string("idle");
    return executive_->planning() ? "planning " + *executive_->planning()
           : executive_->busy()   ? "maneuver " + *executive_->busy()
                                  : std::string("holding");
  };
  return rt_.run(loop);
}

}  // namespace gnc::services
