#pragma once
// Pieces shared by the batch and the streaming SSV evaluators, so that both apply the same definitions
// (docs/design.md §6): the window's end point by interpolation of the cumulative sun angle, the run bookkeeping
// of violating windows, and the final choice of the dwell maximum.
#include <array>
#include <cstdint>
#include <optional>

#include "thermal/direction_grid.hpp"
#include "thermal/ssv_report.hpp"
#include "thermal/ssv_thresholds.hpp"
#include "thermal/sun_sample.hpp"

namespace gnc::thermal {

struct SsvMonitorCodec;

// Two sample times closer than this are the same instant (window ends that fall on a sample).
inline constexpr double kSameInstantS = 1e-6;

// Cumulative sun angle (deg) at t_end, t_a < t_end <= t_b: the sample's value when t_end falls on t_b,
// else linear in time inside the interval (the sun rate is constant between samples).
double cumulative_angle_at(double t_a, double cum_a_deg, double t_b, double cum_b_deg, double t_end);

// Step angle between consecutive body-frame sun vectors, degrees.
double step_angle_deg(const SunSample& a, const SunSample& b);

// The six body half-axes, in the order of kAxisNames.
const std::array<math::Vec3, 6>& body_half_axes();

// Accumulates forward windows in order of their start time.
class RateSummary {
 public:
  explicit RateSummary(const SsvThresholds& thresholds) : threshold_(thresholds.min_avg_rate_deg_per_min) {}
  // A window start whose window is not entirely sunlit (undefined) breaks any run in progress.
  void undefined_window() { close_run(); }
  void defined_window(const RateWindow& window);
  void write_to(SsvReport& report) const;

 private:
  friend struct SsvMonitorCodec;  // the state snapshot (ssv_monitor_snapshot.cpp)
  void close_run();
  double threshold_;
  std::size_t defined_ = 0;
  std::optional<double> min_avg_, min_t_;
  std::optional<SsvWindowRun> open_run_;
  std::vector<SsvWindowRun> runs_;
};

// Best grid direction (dwell in ns, global index) and the six axis dwells → report fields.
void write_dwell(SsvReport& report, const SsvThresholds& thresholds, const DirectionGrid& grid,
                 std::int64_t best_grid_ns, std::size_t best_global_index, const std::array<std::int64_t, 6>& axis_ns);

}  // namespace gnc::thermal
