#include "thermal/ssv_batch.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "thermal/rate_window.hpp"

namespace gnc::thermal {
namespace {

void validate_samples(std::span<const SunSample> samples) {
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (!std::isfinite(samples[k].t_s) || !samples[k].sun_B.allFinite())
      throw std::invalid_argument("sample " + std::to_string(k) + " is not finite");
    if (k > 0 && !(samples[k].t_s > samples[k - 1].t_s))
      throw std::invalid_argument("sample times must strictly increase (sample " + std::to_string(k) + ")");
  }
}

// Cumulative sun angle Θ_k (deg) from the first sample; summed in sample order.
std::vector<double> cumulative_angles(std::span<const SunSample> samples) {
  std::vector<double> cum(samples.size(), 0.0);
  for (std::size_t k = 1; k < samples.size(); ++k) cum[k] = cum[k - 1] + step_angle_deg(samples[k - 1], samples[k]);
  return cum;
}

// Calls emit(k, optional window) for each window start k whose window ends within the data.
template <typename Emit>
void scan_windows(std::span<const SunSample> samples, const SsvThresholds& thresholds, Emit&& emit) {
  const std::size_t n = samples.size();
  const std::vector<double> cum = cumulative_angles(samples);
  std::vector<std::size_t> dark_before(n + 1, 0);  // eclipsed samples among [0, k)
  for (std::size_t k = 0; k < n; ++k) dark_before[k + 1] = dark_before[k] + (samples[k].sunlit ? 0 : 1);
  const double window_s = thresholds.window_min * math::kSecondsPerMinute;
  for (std::size_t k = 0; k < n; ++k) {
    const double t_end = samples[k].t_s + window_s;
    const auto it = std::lower_bound(samples.begin(), samples.end(), t_end - kSameInstantS,
                                     [](const SunSample& s, double t) { return s.t_s < t; });
    if (it == samples.end()) break;  // this and every later window run past the data
    const std::size_t m = static_cast<std::size_t>(it - samples.begin());
    if (dark_before[m + 1] - dark_before[k] > 0) {
      emit(std::optional<RateWindow>{});
      continue;
    }
    const double cum_end = m == k ? cum[m] : cumulative_angle_at(samples[m - 1].t_s, cum[m - 1], samples[m].t_s, cum[m], t_end);
    emit(std::optional<RateWindow>{RateWindow{samples[k].t_s, (cum_end - cum[k]) / thresholds.window_min}});
  }
}

struct DwellInput {
  std::vector<math::Vec3> sun_B;     // sunlit samples with a following interval only
  std::vector<std::int64_t> dt_ns;
};

DwellInput dwell_input(std::span<const SunSample> samples) {
  DwellInput in;
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    if (!samples[k].sunlit) continue;
    in.sun_B.push_back(samples[k].sun_B);
    in.dt_ns.push_back(time_ns(samples[k + 1].t_s) - time_ns(samples[k].t_s));
  }
  return in;
}

std::int64_t dwell_ns(const DwellInput& in, const math::Vec3& d, double cos_half_angle) {
  std::int64_t total = 0;
  for (std::size_t k = 0; k < in.sun_B.size(); ++k)
    if (d.dot(in.sun_B[k]) >= cos_half_angle) total += in.dt_ns[k];
  return total;
}

}  // namespace

std::vector<RateWindow> forward_average_windows(std::span<const SunSample> samples, const SsvThresholds& thresholds) {
  validate(thresholds);
  validate_samples(samples);
  std::vector<RateWindow> out;
  scan_windows(samples, thresholds, [&](const std::optional<RateWindow>& w) {
    if (w) out.push_back(*w);
  });
  return out;
}

double cone_dwell_min(std::span<const SunSample> samples, const math::Vec3& direction_B, const SsvThresholds& thresholds) {
  validate(thresholds);
  validate_samples(samples);
  const double cos_half = std::cos(math::deg_to_rad(thresholds.cone_half_angle_deg));
  return static_cast<double>(dwell_ns(dwell_input(samples), direction_B.normalized(), cos_half)) * 1e-9 /
         math::kSecondsPerMinute;
}

SsvReport evaluate_ssv(std::span<const SunSample> samples, const SsvThresholds& thresholds, const DirectionGrid& grid) {
  validate(thresholds);
  validate_samples(samples);
  SsvReport report;

  RateSummary rate(thresholds);
  scan_windows(samples, thresholds, [&](const std::optional<RateWindow>& w) {
    if (w) rate.defined_window(*w); else rate.undefined_window();
  });
  rate.write_to(report);

  // Dwell: an upper bound per cell (sun within half-angle + the cell's sub-direction spread of its centre)
  // bounds every sub-direction of that cell; cells are then refined exactly in decreasing bound order until
  // no remaining bound can reach the best value (ties broken by the lowest global direction index).
  const double half = math::deg_to_rad(thresholds.cone_half_angle_deg);
  const double cos_half = std::cos(half);
  const DwellInput in = dwell_input(samples);
  std::vector<std::int64_t> bound(grid.cell_count(), 0);
  for (std::size_t k = 0; k < in.sun_B.size(); ++k) {
    const std::int64_t dt = in.dt_ns[k];
    grid.for_each_cell_within(in.sun_B[k], half + grid.max_sub_offset_rad(), [&](std::size_t cell, double) { bound[cell] += dt; });
  }
  std::vector<std::size_t> order(grid.cell_count());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return bound[a] > bound[b]; });
  std::int64_t best_ns = -1;
  std::size_t best_index = static_cast<std::size_t>(DirectionGrid::kCentreSub);
  for (const std::size_t cell : order) {
    if (bound[cell] < best_ns) break;
    for (int sub = 0; sub < DirectionGrid::kSubPerCell; ++sub) {
      const std::int64_t d = dwell_ns(in, grid.direction(cell, sub), cos_half);
      const std::size_t index = cell * DirectionGrid::kSubPerCell + static_cast<std::size_t>(sub);
      if (d > best_ns || (d == best_ns && index < best_index)) {
        best_ns = d;
        best_index = index;
      }
    }
  }
  std::array<std::int64_t, 6> axis_ns{};
  for (std::size_t a = 0; a < 6; ++a) axis_ns[a] = dwell_ns(in, body_half_axes()[a], cos_half);
  write_dwell(report, thresholds, grid, std::max<std::int64_t>(best_ns, 0), best_index, axis_ns);
  return report;
}

}  // namespace gnc::thermal
