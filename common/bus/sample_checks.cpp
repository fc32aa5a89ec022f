#include "bus/sample_checks.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "bus/convert.hpp"
#include "bus/text.hpp"

namespace gnc::bus {
namespace {

// Plausibility bounds, far outside anything the graph produces and far inside what would break a model: an ISS
// orbit is at |r| ~ 6.8e6 m and |v| ~ 7.7e3 m/s; body rates of a station are mrad/s, torques kN·m.
constexpr double kMinOrbitRadiusM = 6.0e6;
constexpr double kMaxOrbitRadiusM = 1.0e8;
constexpr double kMaxSpeedMps = 2.0e4;
constexpr double kMaxRateRadps = 1.0;
constexpr double kMaxAccelRadps2 = 1.0;
constexpr double kMaxTorqueNm = 1.0e7;
constexpr double kMaxAngleDeg = 360.0;
constexpr double kMaxControlRateHz = 1000.0;

template <std::size_t N>
bool valid_utf8(const eprosima::fastrtps::fixed_string<N>& text) {
  return gnc::bus::valid_utf8(std::string_view(text.c_str(), text.size()));
}

bool finite(double x) { return std::isfinite(x); }
bool finite(const gnc::Vector3& v) { return is_finite(v); }
double norm(const gnc::Vector3& v) { return std::sqrt(v.x() * v.x() + v.y() * v.y() + v.z() * v.z()); }
bool bounded(const gnc::Vector3& v, double max_norm) { return finite(v) && norm(v) <= max_norm; }
bool angle(double deg) { return finite(deg) && std::abs(deg) <= kMaxAngleDeg; }

// Unit within kUnitTolerance (the bus's one rule, is_valid_unit): renormalised in place; else false.
bool make_unit(gnc::Quaternion& q) {
  if (!is_valid_unit(q, kUnitTolerance)) return false;
  const double n = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  q.w(q.w() / n);
  q.x(q.x() / n);
  q.y(q.y() / n);
  q.z(q.z() / n);
  return true;
}

bool make_unit(gnc::Vector3& v) {
  const double n = norm(v);
  if (!finite(n) || std::abs(n - 1.0) > kUnitTolerance) return false;
  v.x(v.x() / n);
  v.y(v.y() / n);
  v.z(v.z() / n);
  return true;
}

Refusal check_header(const gnc::Header& h) {
  if (!valid_utf8(h.source())) return "source not UTF-8";
  if (!finite(h.stamp().t_s())) return "time not finite";
  if (h.stamp().t_s() < 0.0) return "time negative";
  if (h.stamp().tick() > kMaxTick) return "tick out of range";
  return std::nullopt;
}

}  // namespace

Refusal check(gnc::EphemerisState& e) {
  if (auto why = check_header(e.header())) return why;
  const double rate = e.control_rate_hz();
  if (!finite(rate) || rate <= 0.0 || rate > kMaxControlRateHz) return "control rate out of range";
  // The clock stamps t = k / rate; anything else is not a tick of this clock.
  const double t = e.header().stamp().t_s();
  const double t_of_tick = static_cast<double>(e.header().stamp().tick()) / rate;
  if (std::abs(t - t_of_tick) > 1e-9 * std::max(1.0, t)) return "time does not match the tick";
  const double scale = e.time_scale();
  if (!finite(scale) || scale < 0.0 || scale > 10000.0 || (scale > 0.0 && scale < 0.01)) return "time scale out of range";
  if (!finite(e.synthetic_beta_deg()) || std::abs(e.synthetic_beta_deg()) > 90.0) return "beta out of range";
  if (!finite(e.beta_deg()) || std::abs(e.beta_deg()) > 90.0) return "beta out of range";
  if (!finite(e.epoch_jd_utc())) return "epoch not finite";
  const double r = norm(e.r_I());
  if (!finite(e.r_I()) || r < kMinOrbitRadiusM || r > kMaxOrbitRadiusM) return "position out of range";
  if (!bounded(e.v_I(), kMaxSpeedMps)) return "velocity out of range";
  if (!make_unit(e.q_L_I())) return "quaternion not unit";
  if (!bounded(e.w_LI_I(), kMaxRateRadps)) return "rate out of range";
  if (!make_unit(e.sun_I())) return "sun vector not unit";
  if (!angle(e.orbit_angle_from_noon_deg())) return "angle out of range";
  for (double x : {e.orbit_noon_t_s(), e.next_orbit_noon_t_s(), e.eclipse_entry_t_s(), e.eclipse_exit_t_s()})
    if (!finite(x)) return "event time not finite";
  return std::nullopt;
}

Refusal check(gnc::AttitudeCommand& c) {
  if (auto why = check_header(c.header())) return why;
  if (!valid_utf8(c.command_id())) return "command id not UTF-8";
  if (c.mode() != gnc::COMMAND_HOLD && c.mode() != gnc::COMMAND_MANEUVER) return "mode out of range";
  if (!make_unit(c.q_B_I()) || !make_unit(c.q_B_L())) return "quaternion not unit";
  if (!bounded(c.w_B(), kMaxRateRadps)) return "rate out of range";
  if (!bounded(c.w_dot_B(), kMaxAccelRadps2)) return "acceleration out of range";
  if (!bounded(c.tau_ff_B(), kMaxTorqueNm)) return "torque out of range";
  return std::nullopt;
}

Refusal check(gnc::AttitudeState& s) {
  if (auto why = check_header(s.header())) return why;
  if (!valid_utf8(s.command_id())) return "command id not UTF-8";
  if (s.mode() != "TRACKING" && s.mode() != "SAFE_HOLD") return "mode out of range";
  if (!make_unit(s.q_B_I()) || !make_unit(s.q_B_L())) return "quaternion not unit";
  if (!angle(s.yaw_deg()) || !angle(s.pitch_deg()) || !angle(s.roll_deg())) return "angle out of range";
  if (!bounded(s.w_B(), kMaxRateRadps)) return "rate out of range";
  if (!bounded(s.tau_cmd_B(), kMaxTorqueNm) || !bounded(s.tau_applied_B(), kMaxTorqueNm) ||
      !bounded(s.tau_env_B(), kMaxTorqueNm))
    return "torque out of range";
  if (!finite(s.propellant_kg()) || s.propellant_kg() < 0.0) return "propellant out of range";
  if (!finite(s.attitude_error_deg()) || s.attitude_error_deg() < 0.0 || s.attitude_error_deg() > 180.0)
    return "angle out of range";
  return std::nullopt;
}

Refusal check(gnc::ThermalStatus& s) {
  if (auto why = check_header(s.header())) return why;
  if (!valid_utf8(s.maneuver_id())) return "maneuver id not UTF-8";
  if (!finite(s.sun_B()) || !finite(s.max_cone_dwell_dir_B())) return "vector not finite";
  for (double x : {s.sun_rate_deg_per_min(), s.window_start_t_s(), s.window_avg_rate_deg_per_min(),
                   s.min_window_avg_rate_deg_per_min()})
    if (!finite(x)) return "rate not finite";
  if (!finite(s.max_cone_dwell_min()) || s.max_cone_dwell_min() < 0.0) return "dwell out of range";
  for (double d : s.axis_dwell_min())
    if (!finite(d) || d < 0.0) return "dwell out of range";
  return std::nullopt;
}

Refusal check(gnc::ManeuverPlan& p) {
  if (auto why = check_header(p.header())) return why;
  if (!valid_utf8(p.plan_id()) || !valid_utf8(p.algorithm()) || !valid_utf8(p.from_attitude()) ||
      !valid_utf8(p.to_attitude()) || !valid_utf8(p.screening()))
    return "text not UTF-8";
  if (p.plan_id().size() == 0) return "plan id empty";
  if (!finite(p.start_t_s()) || p.start_t_s() < 0.0) return "start out of range";
  if (!finite(p.duration_s()) || p.duration_s() <= 0.0) return "duration out of range";
  for (double x : {p.predicted_propellant_kg(), p.eigenaxis_propellant_kg(), p.min_sunlit_avg_rate_deg_per_min(),
                   p.max_cone_dwell_min()})
    if (!finite(x)) return "number not finite";
  double previous_t_s = -1.0;
  for (auto& s : p.samples()) {
    if (!finite(s.t_s()) || s.t_s() <= previous_t_s) return "plan samples not in time order";
    previous_t_s = s.t_s();
    if (!make_unit(s.q_B_I())) return "quaternion not unit";
    if (!bounded(s.w_B(), kMaxRateRadps)) return "rate out of range";
    if (!bounded(s.tau_B(), kMaxTorqueNm)) return "torque out of range";
  }
  return std::nullopt;
}

Refusal check_command(const gnc::GroundCommand& c) {
  if (c.command_id().size() == 0) return "command id is empty";
  if (!valid_utf8(c.command_id())) return "command id is not UTF-8";
  if (!valid_utf8(c.header().source())) return "source is not UTF-8";
  const auto kind = static_cast<std::int64_t>(c.kind());
  if (kind < gnc::GROUND_MANEUVER || kind > gnc::GROUND_SET_TIME_SCALE) return "unknown command kind";
  if (!valid_utf8(c.from_attitude()) || !valid_utf8(c.to_attitude()) || !valid_utf8(c.alarm_id()) ||
      !valid_utf8(c.algorithm()) || !valid_utf8(c.start()))
    return "a text field is not UTF-8";
  if (!finite(c.duration_min())) return "duration is not a finite number";
  if (!finite(c.time_scale())) return "time scale is not a finite number";
  return std::nullopt;
}

Refusal TickOrder::admit(std::uint64_t writer_key, std::uint64_t tick) {
  const auto admitted = [&] {
    newest_ = tick;
    owner_ = writer_key;
    owner_lost_ = false;
    refused_jump_.reset();
    return Refusal{};
  };
  if (!newest_) return admitted();
  if (tick == *newest_) {
    if (writer_key != owner_ && owner_lost_) owner_ = writer_key, owner_lost_ = false;  // a restarted writer repeats
    return std::nullopt;
  }
  if (tick < *newest_) return "tick went backwards";
  if (tick - *newest_ <= max_step_ticks_) return admitted();
  const bool may_resync = writer_key == owner_ || owner_lost_;
  if (may_resync && refused_jump_ && refused_jump_->writer_key == writer_key && tick > refused_jump_->tick &&
      tick - refused_jump_->tick <= max_step_ticks_)
    return admitted();  // the jump is confirmed by its successor: the stream moved on
  if (may_resync) refused_jump_ = Jump{writer_key, tick};
  return "tick jumped ahead";
}

void TickOrder::release(std::uint64_t writer_key) {
  if (newest_ && writer_key == owner_) owner_lost_ = true;
}

}  // namespace gnc::bus
