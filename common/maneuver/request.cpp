#include "maneuver/request.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace gnc::maneuver {
namespace {

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

bool is_optimal(const std::string& algorithm) { return algorithm == "opm" || algorithm == "tcopm"; }

std::variant<ResolvedRequest, std::string> resolve(const ManeuverRequest& r, const math::Quat& current_q_B_L, double t_now_s,
                                                   double dt_s, const ephem::EphemerisModel& ephemeris, const Envelope& env,
                                                   double now_lead_s) {
  ResolvedRequest out;
  out.id = r.id;
  if (r.id.empty()) return std::string("command id is empty");
  if (r.algorithm != "eigenaxis" && r.algorithm != "opm" && r.algorithm != "tcopm")
    return "unknown algorithm '" + r.algorithm + "' (expected eigenaxis, opm or tcopm)";
  out.algorithm = r.algorithm;
  try {
    out.to = frames::parse_attitude(r.to_attitude);
    if (!r.from_attitude.empty()) out.from = frames::parse_attitude(r.from_attitude);
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  if (r.from_attitude.empty()) {
    out.from.text = "current";
    out.from.ypr = frames::ypr_from_q_B_L(current_q_B_L);
  } else {
    const double off_deg = math::rad_to_deg(math::attitude_error_rad(out.from.q_B_L(), current_q_B_L));
    if (off_deg > env.from_tolerance_deg)
      return "--from " + out.from.text + " is " + number(std::round(off_deg * 10) / 10) + " deg from the attitude held now";
  }
  if (!std::isfinite(r.duration_min)) return std::string("duration is not a finite number");
  if (!(r.duration_min > 0.0)) return "duration must be positive (got " + number(r.duration_min) + " min)";
  if (r.duration_min > env.max_duration_min) return "duration above " + number(env.max_duration_min) + " min";
  out.duration_s = r.duration_min * 60.0;
  if (out.duration_s < dt_s) return "duration " + number(out.duration_s) + " s is shorter than one control period (" + number(dt_s) + " s)";

  const double earliest = t_now_s + dt_s;
  if (r.start == "now") {
    out.t0_s = std::max(earliest, t_now_s + now_lead_s);
  } else if (r.start == "orbit-noon") {
    out.t0_s = ephemeris.next_orbit_noon(earliest);
  } else if (r.start.rfind("t=", 0) == 0) {
    double t = 0.0;
    const char* first = r.start.data() + 2;
    const char* last = r.start.data() + r.start.size();
    const auto [ptr, ec] = std::from_chars(first, last, t);
    if (ec != std::errc() || ptr != last || !std::isfinite(t)) return "start '" + r.start + "' is not t=SECONDS";
    if (t < earliest) return "start time t=" + number(t) + " s is in the past (now " + number(t_now_s) + " s)";
    if (t > t_now_s + env.max_start_lead_s)
      return "start time t=" + number(t) + " s is more than " + number(env.max_start_lead_s / 86400.0) + " days ahead (now " +
             number(t_now_s) + " s)";
    out.t0_s = t;
  } else {
    return "unknown start '" + r.start + "' (expected now, orbit-noon or t=SECONDS)";
  }
  if (is_optimal(out.algorithm)) return out;  // envelope: a constraint of the NLP, checked by OptimalPlanner
  // Eigenaxis peak rate relative to LVLH for the 10/80/10 profile: θ / (0.9 T).
  const double angle_deg = math::rad_to_deg(math::attitude_error_rad(out.from.q_B_L(), out.to.q_B_L()));
  const double peak_deg_per_s = angle_deg / (0.9 * out.duration_s);
  if (peak_deg_per_s > env.max_rate_rel_lvlh_deg_per_s)
    return "peak rate " + number(std::round(peak_deg_per_s * 1000) / 1000) + " deg/s exceeds the " +
           number(env.max_rate_rel_lvlh_deg_per_s) + " deg/s envelope; lengthen the maneuver";
  return out;
}

}  // namespace gnc::maneuver
