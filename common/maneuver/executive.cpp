#include "maneuver/executive.hpp"

#include <stdexcept>

namespace gnc::maneuver {

Executive::Executive(const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& ephemeris,
                     const thermal::SsvThresholds& thresholds, const math::Quat& initial_q_B_L, std::string initial_id,
                     const ExecutiveOptions& options)
    : model_(model), ephemeris_(ephemeris), thresholds_(thresholds), options_(options) {
  hold_at(initial_q_B_L, 0.0, std::move(initial_id));
  last_ = hold_->at(0.0);
}

void Executive::hold_at(const math::Quat& q_B_L, double t_s, std::string id) {
  planning::EigenaxisRequest r;
  r.q_B_L0 = q_B_L;
  r.q_B_Lf = q_B_L;
  r.t0_s = t_s;
  r.duration_s = 1.0;
  hold_ = std::make_unique<planning::EigenaxisManeuver>(r, model_, ephemeris_);
  hold_q_B_L_ = math::canonical(q_B_L);
  hold_t0_s_ = t_s;
  context_id_ = std::move(id);
}

std::variant<Plan, std::string> Executive::plan(const ManeuverRequest& request, double t_now_s) const {
  if (busy()) return busy_reason();
  auto resolved = resolve(request, hold_q_B_L_, t_now_s, options_.control_dt_s, ephemeris_, options_.envelope);
  if (auto* reason = std::get_if<std::string>(&resolved)) return *reason;
  if (std::get<ResolvedRequest>(resolved).algorithm != "eigenaxis")
    return "algorithm " + request.algorithm + " is planned by the optimal planner, not the executive";
  try {
    Plan p = eigenaxis_plan_for(std::get<ResolvedRequest>(resolved));
    const double propellant = p.screening.predicted_propellant_kg;
    p.screening = screen(p.samples, propellant, propellant, thresholds_);
    return p;
  } catch (const std::invalid_argument& e) {
    return std::string("cannot plan: ") + e.what();
  }
}

Plan Executive::eigenaxis_plan_for(const ResolvedRequest& request) const {
  Plan p;
  p.request = request;
  planning::EigenaxisRequest r;
  r.q_B_L0 = p.request.from.q_B_L();
  r.q_B_Lf = p.request.to.q_B_L();
  r.t0_s = p.request.t0_s;
  r.duration_s = p.request.duration_s;
  const auto path = std::make_shared<const planning::EigenaxisManeuver>(r, model_, ephemeris_);
  p.reference = [path](double t) { return path->at(t); };
  p.samples = path->sample(options_.plan_sample_dt_s);
  p.screening.predicted_propellant_kg = path->predicted_propellant_kg();
  p.screening.eigenaxis_propellant_kg = p.screening.predicted_propellant_kg;
  p.detail = "eigenaxis";
  return p;
}

void Executive::restore(const Snapshot& s, std::optional<Plan> plan) {
  hold_at(s.hold_q_B_L, s.hold_t0_s, s.context_id);
  plan_ = std::move(plan);
  planning_.reset();
  started_ = plan_ && s.started;
  last_ = hold_->at(s.hold_t0_s);
}

std::optional<std::string> Executive::end_and_hold(const math::Quat& q_B_L, double t_now_s, const std::string& id) {
  std::optional<std::string> ended;
  if (plan_) ended = plan_->request.id;
  else if (planning_) ended = planning_;
  plan_.reset();
  planning_.reset();
  started_ = false;
  hold_at(q_B_L, t_now_s, id);
  return ended;
}

std::optional<std::string> Executive::busy() const {
  if (planning_) return planning_;
  if (plan_) return plan_->request.id;
  return std::nullopt;
}

void Executive::begin_planning(const std::string& id) {
  if (busy()) throw std::logic_error("a maneuver is already in progress");
  planning_ = id;
}

void Executive::end_planning() { planning_.reset(); }

std::string Executive::busy_reason() const {
  if (planning_) return "maneuver " + *planning_ + " is being planned; abort it first";
  if (plan_) return "maneuver " + plan_->request.id + " is in progress; abort it first";
  return "";
}

void Executive::commit(Plan plan) {
  if (busy()) throw std::logic_error("a maneuver is already in progress");
  plan_ = std::move(plan);
  started_ = false;
}

std::optional<std::string> Executive::hold(const std::string& id, const std::string& attitude, double t_now_s) {
  if (busy()) return busy_reason();
  math::Quat target = hold_q_B_L_;
  if (!attitude.empty()) {
    try {
      target = frames::parse_attitude(attitude).q_B_L();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    const double off_deg = math::rad_to_deg(math::attitude_error_rad(target, hold_q_B_L_));
    if (off_deg > options_.envelope.from_tolerance_deg)
      return "hold target is " + std::to_string(off_deg).substr(0, 5) + " deg away; use a maneuver to get there";
  }
  hold_at(target, t_now_s, id);
  return std::nullopt;
}

std::variant<std::string, std::string> Executive::abort(const std::string& id, double t_now_s) {
  if (planning_) {
    const std::string aborted = *planning_;
    planning_.reset();
    hold_at(last_.q_B_L, t_now_s, id);
    return std::variant<std::string, std::string>(std::in_place_index<0>, aborted);
  }
  if (!plan_) return std::variant<std::string, std::string>(std::in_place_index<1>, "nothing to abort");
  const std::string aborted = plan_->request.id;
  plan_.reset();
  started_ = false;
  hold_at(last_.q_B_L, t_now_s, id);
  return std::variant<std::string, std::string>(std::in_place_index<0>, aborted);
}

TickReference Executive::at_tick(double t_s) {
  TickReference out;
  if (plan_ && !started_ && t_s >= plan_->t0_s() - 1e-9) {
    started_ = true;
    context_id_ = plan_->request.id;
    out.events.push_back({EventKind::kStarted, plan_->request.id});
  }
  if (plan_ && started_ && t_s >= plan_->tf_s() - 1e-9) {
    const std::string id = plan_->request.id;
    const math::Quat final_q_B_L = plan_->request.to.q_B_L();
    plan_.reset();
    started_ = false;
    hold_at(final_q_B_L, t_s, id);  // the completed maneuver's id stays the context while holding its target
    out.events.push_back({EventKind::kCompleted, id});
  }
  out.maneuvering = plan_ && started_;
  out.reference = out.maneuvering ? plan_->reference(t_s) : hold_->at(t_s);
  out.context_id = context_id_;
  last_ = out.reference;
  return out;
}

}  // namespace gnc::maneuver
