#include "console/decimated_series.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gnc::console {

DecimatedSeries::DecimatedSeries(double bin_s, double max_wall_s, std::size_t capacity)
    : bin_s_(bin_s), max_wall_s_(max_wall_s), capacity_(capacity) {
  if (!(bin_s > 0.0) || !(max_wall_s > 0.0) || capacity == 0)
    throw std::invalid_argument("DecimatedSeries: bin, wall bound and capacity must be positive");
}

void DecimatedSeries::add(const SeriesPoint& sample, double wall_s) {
  const double last_t = open_ ? open_->t_s : (points_.empty() ? -INFINITY : points_.back().t_s);
  if (sample.t_s < last_t) {
    points_.clear();
    open_.reset();
    first_index_ = 0;
    ++generation_;
  }
  if (open_ && (sample.t_s - open_first_t_s_ >= bin_s_ || wall_s - open_wall_s_ >= max_wall_s_)) close_bin();
  if (!open_) {
    open_ = sample;
    open_first_t_s_ = sample.t_s;
    open_wall_s_ = wall_s;
    return;
  }
  SeriesPoint& bin = *open_;
  bin.t_s = sample.t_s;
  bin.sun_rate_deg_per_min = std::min(bin.sun_rate_deg_per_min, sample.sun_rate_deg_per_min);
  if (sample.window_avg_deg_per_min)
    bin.window_avg_deg_per_min = bin.window_avg_deg_per_min ? std::min(*bin.window_avg_deg_per_min, *sample.window_avg_deg_per_min)
                                                            : *sample.window_avg_deg_per_min;
  bin.max_cone_dwell_min = std::max(bin.max_cone_dwell_min, sample.max_cone_dwell_min);
  bin.sunlit = bin.sunlit && sample.sunlit;
}

void DecimatedSeries::flush_if_stale(double wall_s) {
  if (open_ && wall_s - open_wall_s_ >= max_wall_s_) close_bin();
}

void DecimatedSeries::close_bin() {
  points_.push_back(*open_);
  open_.reset();
  while (points_.size() > capacity_) {
    points_.pop_front();
    ++first_index_;
  }
}

std::vector<SeriesPoint> DecimatedSeries::since(std::uint64_t index) const {
  const std::uint64_t from = std::max(index, first_index_);
  if (from >= end_index()) return {};
  return {points_.begin() + static_cast<std::ptrdiff_t>(from - first_index_), points_.end()};
}

}  // namespace gnc::console
