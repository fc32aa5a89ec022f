#pragma once
// The live SSV curves, decimated for a browser (docs/console.md): at lockstep the bus carries ~1000 ticks per wall
// second, far more than a chart can draw or a page should parse. One point per bin, closed when the bin spans
// `bin_s` of sim time or `max_wall_s` of wall time (so a real-time run still updates a few times a second). A
// bin keeps the worst of what it saw -- the lowest sun rate and window average, the longest dwell, eclipse if any
// sample was eclipsed -- so decimation can hide a recovery, never a violation.
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace gnc::console {

struct SeriesPoint {
  double t_s = 0.0;  // the bin's last sample
  double sun_rate_deg_per_min = 0.0;
  std::optional<double> window_avg_deg_per_min;  // none while no sample of the bin had a fully sunlit window
  double max_cone_dwell_min = 0.0;
  bool sunlit = true;
};

class DecimatedSeries {
 public:
  // Throws std::invalid_argument for a non-positive bin, wall bound or capacity.
  DecimatedSeries(double bin_s, double max_wall_s, std::size_t capacity);

  // One sample at wall time `wall_s` (any monotonic clock). A sim time before the last sample starts the series
  // over (a replay or a restarted clock went back): generation() changes and the old points are gone.
  void add(const SeriesPoint& sample, double wall_s);
  // Closes the open bin if it is older than max_wall_s of wall time (called on the update cadence, so a paused
  // clock still shows its last point).
  void flush_if_stale(double wall_s);

  // Points are numbered from 0 in each generation; the oldest beyond the capacity are dropped.
  std::uint64_t generation() const { return generation_; }
  std::uint64_t end_index() const { return first_index_ + points_.size(); }
  std::uint64_t first_index() const { return first_index_; }
  // The closed points with index >= `index` (from the oldest kept when `index` was dropped).
  std::vector<SeriesPoint> since(std::uint64_t index) const;

 private:
  void close_bin();

  double bin_s_, max_wall_s_;
  std::size_t capacity_;
  std::deque<SeriesPoint> points_;
  std::uint64_t first_index_ = 0, generation_ = 0;
  std::optional<SeriesPoint> open_;
  double open_first_t_s_ = 0.0, open_wall_s_ = 0.0;
};

}  // namespace gnc::console
