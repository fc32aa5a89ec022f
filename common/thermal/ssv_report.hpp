#pragma once
// What the SSV screening of a trajectory finds (docs/design.md §6, §12 `ssv`).
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "math/rotation.hpp"

namespace gnc::thermal {

// A defined forward window: [t_start, t_start + window] entirely sunlit.
struct RateWindow {
  double t_start_s = 0.0;
  double avg_rate_deg_per_min = 0.0;
};

// A maximal run of consecutive defined windows whose average is below the threshold.
struct SsvWindowRun {
  double t_start_s = 0.0;   // first violating window start of the run
  double t_end_s = 0.0;     // last violating window start of the run
  double t_worst_s = 0.0;   // start of the run's lowest window
  double min_avg_rate_deg_per_min = 0.0;
};

inline constexpr std::array<std::string_view, 6> kAxisNames{"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

struct SsvReport {
  // Rate test (the paper's conservative form).
  std::size_t sunlit_windows = 0;  // number of defined (fully sunlit) forward windows
  std::optional<double> min_forward_avg_rate_deg_per_min;
  std::optional<double> min_forward_avg_t_start_s;
  bool rate_ssv = false;
  std::vector<SsvWindowRun> ssv_windows;
  // Dwell test (the underlying requirement).
  double max_cone_dwell_min = 0.0;
  math::Vec3 max_cone_dwell_dir_B = math::Vec3::UnitX();
  std::array<double, 6> axis_dwell_min{};  // order of kAxisNames
  bool dwell_ssv = false;
};

}  // namespace gnc::thermal
