#pragma once
// SSV metrics of a whole trajectory at once (docs/design.md §6). Independent algorithm from the streaming monitor
// (prefix sums + binary search for the rate test; bound-and-refine over the direction grid for the dwell).
#include <span>
#include <vector>

#include "thermal/direction_grid.hpp"
#include "thermal/ssv_report.hpp"
#include "thermal/ssv_thresholds.hpp"
#include "thermal/sun_sample.hpp"

namespace gnc::thermal {

// Throws std::invalid_argument when times are not strictly increasing or a sample is not finite.
SsvReport evaluate_ssv(std::span<const SunSample> samples, const SsvThresholds& thresholds = {},
                       const DirectionGrid& grid = DirectionGrid::standard());

// Every defined forward window (for plots: the seed's "20-min average" curve).
std::vector<RateWindow> forward_average_windows(std::span<const SunSample> samples,
                                                const SsvThresholds& thresholds = {});

// Cumulative sunlit dwell (minutes) of one body direction: D(d) of docs/design.md §6 item 3.
double cone_dwell_min(std::span<const SunSample> samples, const math::Vec3& direction_B,
                      const SsvThresholds& thresholds = {});

}  // namespace gnc::thermal
