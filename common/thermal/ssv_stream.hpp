#pragma once
// Streaming SSV monitor (docs/design.md §6): sample by sample, memory bounded by the forward window plus the direction
// grid. Gives the same report as evaluate_ssv() on the same samples (dwell bit-identical, in integer ns).
// Live use: the window reported when a sample arrives is the one that ends at it (A at t − window).
#include <deque>
#include <optional>
#include <vector>

#include "thermal/direction_grid.hpp"
#include "thermal/rate_window.hpp"

namespace gnc::thermal {

class SsvMonitor {
 public:
  explicit SsvMonitor(const SsvThresholds& thresholds = {}, const DirectionGrid& grid = DirectionGrid::standard());

  // Adds the next sample; returns the forward windows completed by it (defined or not; usually zero or one).
  // Throws std::invalid_argument when the sample is not finite or not later than the previous one (the
  // monitor's state is unchanged then).
  struct Completed {
    double t_start_s;
    std::optional<double> avg_rate_deg_per_min;  // empty when the window was not entirely sunlit
  };
  std::vector<Completed> push(const SunSample& sample);

  // Starts a new accumulation (e.g. at a maneuver start): dwell and windows restart from nothing.
  void reset();

  // Early warning (docs/design.md §6.1): the average of the window that completes lookahead_min after the last
  // sample, its unseen part at the last sun rate. Empty when that window has an eclipsed sample so far, or began
  // before the accumulation did.
  std::optional<double> projected_window_avg(double lookahead_min) const;

  std::size_t samples_seen() const { return samples_seen_; }
  std::optional<double> last_sun_rate_deg_per_min() const { return last_rate_; }
  // Largest cone dwell so far (minutes) and its direction; six axis dwells.
  double max_cone_dwell_min() const;
  // The report over everything pushed so far (windows still open at the end are undefined, as in batch).
  SsvReport report() const;

 private:
  friend struct SsvMonitorCodec;  // the state snapshot (ssv_monitor_snapshot.cpp) reads and restores every member
  struct Entry {
    double t_s;
    double cum_deg;
    bool sunlit;
    std::size_t dark_through;  // eclipsed samples up to and including this one
  };
  SsvReport report_dwell() const;
  void accumulate_dwell(const SunSample& sample, std::int64_t dt_ns);
  void consider(std::size_t cell);

  SsvThresholds thresholds_;
  const DirectionGrid* grid_;
  double half_rad_, cos_half_, cos_inner_, outer_rad_;

  std::optional<SunSample> last_;
  double last_cum_deg_ = 0.0;  // cumulative sun angle since the first sample, summed in sample order
  std::deque<Entry> window_;
  std::size_t dark_count_ = 0;
  std::size_t samples_seen_ = 0;
  std::optional<double> last_rate_;
  RateSummary rate_;

  std::vector<std::int64_t> cell_full_ns_;  // dwell common to every sub-direction of a cell
  std::vector<std::int64_t> sub_ns_;        // extra dwell of each sub-direction (cap boundary crossed the cell)
  std::vector<std::int64_t> cell_sub_max_ns_;
  std::vector<std::uint8_t> cell_sub_argmax_;
  std::int64_t best_ns_ = 0;
  std::size_t best_index_ = DirectionGrid::kCentreSub;
  std::array<std::int64_t, 6> axis_ns_{};
};

}  // namespace gnc::thermal
