#pragma once
// Thresholds of the static-sun-vector requirement (seed 000, "The thermal requirement"; docs/design.md §6).
// Defaults are the paper's; the configuration file may override them.
namespace gnc::thermal {

struct SsvThresholds {
  double cone_half_angle_deg = 16.7;        // sun within this half-cone of a body direction...
  double dwell_limit_min = 20.0;            // ...for this cumulative sunlit time → SSV (dwell)
  double window_min = 20.0;                 // forward-average window
  double min_avg_rate_deg_per_min = 1.67;   // 33.4° / 20 min; a lower sunlit window average → SSV (rate)
};

// Throws std::invalid_argument when a threshold is non-finite or outside its physical range.
void validate(const SsvThresholds& thresholds);

}  // namespace gnc::thermal
