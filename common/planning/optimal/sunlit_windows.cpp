#include "planning/optimal/sunlit_windows.hpp"

#include <algorithm>
#include <cmath>

namespace gnc::planning::optimal {

std::vector<SunlitWindow> sunlit_windows(const ephem::EphemerisModel& ephemeris, double t0_s, double tf_s,
                                         double window_s, const std::vector<double>& grid_times_s,
                                         double probe_step_s) {
  // Sunlit flag on a fine probe grid; prefix count of eclipsed probes.
  const int n = std::max(2, static_cast<int>(std::ceil((tf_s - t0_s) / probe_step_s)) + 1);
  const double step = (tf_s - t0_s) / (n - 1);
  std::vector<int> dark_prefix(static_cast<std::size_t>(n) + 1, 0);
  std::vector<double> edges;  // times where the sunlit flag changes (midway between probes)
  bool prev = ephemeris.sunlit(t0_s);
  for (int i = 0; i < n; ++i) {
    const bool lit = ephemeris.sunlit(t0_s + i * step);
    dark_prefix[static_cast<std::size_t>(i) + 1] = dark_prefix[static_cast<std::size_t>(i)] + (lit ? 0 : 1);
    if (i > 0 && lit != prev) {
      // Bisect the flag change to 1 ms.
      double a = t0_s + (i - 1) * step, b = t0_s + i * step;
      while (b - a > 1e-3) {
        const double c = 0.5 * (a + b);
        (ephemeris.sunlit(c) == prev ? a : b) = c;
      }
      edges.push_back(lit ? b : a);  // exit: first lit time; entry: last lit time
      edges.push_back(lit ? b : a - window_s);
    }
    prev = lit;
  }
  std::vector<double> starts = grid_times_s;
  starts.insert(starts.end(), edges.begin(), edges.end());
  std::sort(starts.begin(), starts.end());
  std::vector<SunlitWindow> out;
  for (double ta : starts) {
    const double tb = ta + window_s;
    if (ta < t0_s - 1e-9 || tb > tf_s + 1e-9) continue;
    const auto i0 = static_cast<std::size_t>(std::max(0.0, std::floor((ta - t0_s) / step)));
    const auto i1 = static_cast<std::size_t>(std::min<double>(n - 1, std::ceil((tb - t0_s) / step)));
    // Probes strictly inside plus the exact ends.
    bool lit = ephemeris.sunlit(ta) && ephemeris.sunlit(std::min(tb, tf_s));
    if (lit && i1 > i0 + 1) lit = dark_prefix[i1] - dark_prefix[i0 + 1] == 0;
    if (!lit) continue;
    if (!out.empty() && std::abs(out.back().t_start_s - ta) < 1e-6) continue;
    out.push_back({ta, std::min(tb, tf_s)});
  }
  return out;
}

}  // namespace gnc::planning::optimal
