#include "thermal/rate_window.hpp"

#include <cmath>
#include <stdexcept>

namespace gnc::thermal {

void validate(const SsvThresholds& t) {
  const auto check = [](double v, double lo, double hi, const char* name) {
    if (!std::isfinite(v) || !(v > lo && v <= hi))
      throw std::invalid_argument(std::string("SSV threshold ") + name + " out of range");
  };
  check(t.cone_half_angle_deg, 0.0, 90.0, "cone_half_angle_deg");
  check(t.dwell_limit_min, 0.0, 1e6, "dwell_limit_min");
  check(t.window_min, 0.0, 1e4, "window_min");
  check(t.min_avg_rate_deg_per_min, 0.0, 1e4, "min_avg_rate_deg_per_min");
}

double cumulative_angle_at(double t_a, double cum_a_deg, double t_b, double cum_b_deg, double t_end) {
  if (t_b - t_end <= kSameInstantS) return cum_b_deg;
  return cum_a_deg + (cum_b_deg - cum_a_deg) * ((t_end - t_a) / (t_b - t_a));
}

double step_angle_deg(const SunSample& a, const SunSample& b) {
  return math::rad_to_deg(math::angle_between_rad(a.sun_B, b.sun_B));
}

const std::array<math::Vec3, 6>& body_half_axes() {
  static const std::array<math::Vec3, 6> axes{math::Vec3::UnitX(), -math::Vec3::UnitX(), math::Vec3::UnitY(),
                                              -math::Vec3::UnitY(), math::Vec3::UnitZ(), -math::Vec3::UnitZ()};
  return axes;
}

void RateSummary::defined_window(const RateWindow& w) {
  ++defined_;
  if (!min_avg_ || w.avg_rate_deg_per_min < *min_avg_) {
    min_avg_ = w.avg_rate_deg_per_min;
    min_t_ = w.t_start_s;
  }
  if (!(w.avg_rate_deg_per_min < threshold_)) {
    close_run();
    return;
  }
  if (!open_run_) {
    open_run_ = SsvWindowRun{w.t_start_s, w.t_start_s, w.t_start_s, w.avg_rate_deg_per_min};
    return;
  }
  open_run_->t_end_s = w.t_start_s;
  if (w.avg_rate_deg_per_min < open_run_->min_avg_rate_deg_per_min) {
    open_run_->min_avg_rate_deg_per_min = w.avg_rate_deg_per_min;
    open_run_->t_worst_s = w.t_start_s;
  }
}

void RateSummary::close_run() {
  if (open_run_) runs_.push_back(*open_run_);
  open_run_.reset();
}

void RateSummary::write_to(SsvReport& report) const {
  report.sunlit_windows = defined_;
  report.min_forward_avg_rate_deg_per_min = min_avg_;
  report.min_forward_avg_t_start_s = min_t_;
  report.ssv_windows = runs_;
  if (open_run_) report.ssv_windows.push_back(*open_run_);
  report.rate_ssv = !report.ssv_windows.empty();
}

void write_dwell(SsvReport& report, const SsvThresholds& thresholds, const DirectionGrid& grid,
                 std::int64_t best_grid_ns, std::size_t best_global_index, const std::array<std::int64_t, 6>& axis_ns) {
  std::int64_t best_ns = best_grid_ns;
  math::Vec3 best_dir = grid.direction(best_global_index / DirectionGrid::kSubPerCell,
                                       static_cast<int>(best_global_index % DirectionGrid::kSubPerCell));
  for (std::size_t a = 0; a < axis_ns.size(); ++a) {
    report.axis_dwell_min[a] = static_cast<double>(axis_ns[a]) * 1e-9 / math::kSecondsPerMinute;
    if (axis_ns[a] > best_ns) {
      best_ns = axis_ns[a];
      best_dir = body_half_axes()[a];
    }
  }
  report.max_cone_dwell_min = static_cast<double>(best_ns) * 1e-9 / math::kSecondsPerMinute;
  report.max_cone_dwell_dir_B = best_dir;
  report.dwell_ssv = best_ns >= std::llround(thresholds.dwell_limit_min * math::kSecondsPerMinute * 1e9);
}

}  // namespace gnc::thermal
