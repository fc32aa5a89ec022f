#include "maneuver/screening.hpp"

#include <cstdio>

#include "thermal/ssv_batch.hpp"
#include "trajectory/sun_samples.hpp"

namespace gnc::maneuver {

Screening screen(const trajectory::Trajectory& planned, double predicted_kg, double eigenaxis_kg, const thermal::SsvThresholds& th) {
  Screening s;
  s.predicted_propellant_kg = predicted_kg;
  s.eigenaxis_propellant_kg = eigenaxis_kg;
  s.ssv = thermal::evaluate_ssv(trajectory::sun_samples(planned), th);
  char buf[200];
  const double min_avg = s.ssv.min_forward_avg_rate_deg_per_min.value_or(-1.0);
  std::snprintf(buf, sizeof buf, "predicted SSV: rate %s (min sunlit avg %s deg/min), dwell %s (max %.1f min)",
                s.ssv.rate_ssv ? "YES" : "no", min_avg < 0 ? "n/a" : std::to_string(min_avg).substr(0, 5).c_str(),
                s.ssv.dwell_ssv ? "YES" : "no", s.ssv.max_cone_dwell_min);
  s.verdict = buf;
  return s;
}

std::optional<std::string> ssv_refusal(const Screening& s, bool accept_ssv, const thermal::SsvThresholds& th) {
  if (accept_ssv || (!s.ssv.rate_ssv && !s.ssv.dwell_ssv)) return std::nullopt;
  char buf[200];
  std::string what;
  if (s.ssv.rate_ssv) {
    std::snprintf(buf, sizeof buf, "rate (sunlit 20-min average %.2f < %.2f deg/min)", s.ssv.min_forward_avg_rate_deg_per_min.value_or(0.0),
                  th.min_avg_rate_deg_per_min);
    what = buf;
  }
  if (s.ssv.dwell_ssv) {
    std::snprintf(buf, sizeof buf, "dwell (%.1f min in one %.1f-deg cone >= %.1f min)", s.ssv.max_cone_dwell_min, th.cone_half_angle_deg,
                  th.dwell_limit_min);
    what += (what.empty() ? "" : " and ") + std::string(buf);
  }
  return "screening predicts an SSV: " + what + "; not flown (send it again with --accept-ssv to fly it knowingly)";
}

}  // namespace gnc::maneuver
