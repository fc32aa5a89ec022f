#pragma once
// The TCOPM's thermal windows (docs/design.md §8), known before solving because eclipse depends on the orbit position
// only: every window [t_a, t_a + W] inside the maneuver that is entirely sunlit, with t_a on every collocation
// point plus the sunlit-span edges (eclipse exit, eclipse entry − W), so the windows the screening will see
// between points are bracketed by constrained ones.
#include <vector>

#include "ephemeris/ephemeris_model.hpp"

namespace gnc::planning::optimal {

struct SunlitWindow {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
};

// `grid_times_s` must be sorted; sunlit is tested every `probe_step_s` and at the window ends.
std::vector<SunlitWindow> sunlit_windows(const ephem::EphemerisModel& ephemeris, double t0_s, double tf_s,
                                         double window_s, const std::vector<double>& grid_times_s,
                                         double probe_step_s = 5.0);

}  // namespace gnc::planning::optimal
