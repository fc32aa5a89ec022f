#include "thermal/ssv_stream.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gnc::thermal {

SsvMonitor::SsvMonitor(const SsvThresholds& thresholds, const DirectionGrid& grid)
    : thresholds_(thresholds), grid_(&grid), rate_(thresholds) {
  validate(thresholds_);
  half_rad_ = math::deg_to_rad(thresholds_.cone_half_angle_deg);
  cos_half_ = std::cos(half_rad_);
  // A cell whose centre is within (half − spread) has every sub-direction inside the cone (triangle
  // inequality); one beyond (half + spread) has none.
  cos_inner_ = std::cos(std::max(0.0, half_rad_ - grid.max_sub_offset_rad()));
  outer_rad_ = half_rad_ + grid.max_sub_offset_rad();
  reset();
}

void SsvMonitor::reset() {
  last_.reset();
  last_cum_deg_ = 0.0;
  window_.clear();
  dark_count_ = 0;
  samples_seen_ = 0;
  last_rate_.reset();
  rate_ = RateSummary(thresholds_);
  cell_full_ns_.assign(grid_->cell_count(), 0);
  sub_ns_.assign(grid_->direction_count(), 0);
  cell_sub_max_ns_.assign(grid_->cell_count(), 0);
  cell_sub_argmax_.assign(grid_->cell_count(), 0);
  best_ns_ = 0;
  best_index_ = DirectionGrid::kCentreSub;
  axis_ns_.fill(0);
}

void SsvMonitor::consider(std::size_t cell) {
  const std::int64_t value = cell_full_ns_[cell] + cell_sub_max_ns_[cell];
  const std::size_t index = cell * DirectionGrid::kSubPerCell + cell_sub_argmax_[cell];
  if (value > best_ns_ || (value == best_ns_ && index < best_index_)) {
    best_ns_ = value;
    best_index_ = index;
  }
}

void SsvMonitor::accumulate_dwell(const SunSample& s, std::int64_t dt_ns) {
  grid_->for_each_cell_within(s.sun_B, outer_rad_, [&](std::size_t cell, double centre_dot) {
    if (centre_dot >= cos_inner_) {
      cell_full_ns_[cell] += dt_ns;
    } else {
      std::int64_t* subs = &sub_ns_[cell * DirectionGrid::kSubPerCell];
      for (int sub = 0; sub < DirectionGrid::kSubPerCell; ++sub) {
        if (!(grid_->direction(cell, sub).dot(s.sun_B) >= cos_half_)) continue;
        subs[sub] += dt_ns;
        if (subs[sub] > cell_sub_max_ns_[cell] || (subs[sub] == cell_sub_max_ns_[cell] && sub < cell_sub_argmax_[cell])) {
          cell_sub_max_ns_[cell] = subs[sub];
          cell_sub_argmax_[cell] = static_cast<std::uint8_t>(sub);
        }
      }
    }
    consider(cell);
  });
  for (std::size_t a = 0; a < 6; ++a)
    if (body_half_axes()[a].dot(s.sun_B) >= cos_half_) axis_ns_[a] += dt_ns;
}

std::vector<SsvMonitor::Completed> SsvMonitor::push(const SunSample& sample) {
  if (!std::isfinite(sample.t_s) || !sample.sun_B.allFinite())
    throw std::invalid_argument("SSV monitor: sample is not finite");
  if (last_ && !(sample.t_s > last_->t_s))
    throw std::invalid_argument("SSV monitor: sample time does not increase");

  double cum = 0.0;
  if (last_) {
    cum = last_cum_deg_ + step_angle_deg(*last_, sample);
    last_rate_ = sun_rate_deg_per_min(*last_, sample);
    if (last_->sunlit) accumulate_dwell(*last_, time_ns(sample.t_s) - time_ns(last_->t_s));
  }
  dark_count_ += sample.sunlit ? 0 : 1;
  window_.push_back({sample.t_s, cum, sample.sunlit, dark_count_});
  last_ = sample;
  last_cum_deg_ = cum;
  ++samples_seen_;

  std::vector<Completed> done;
  const double window_s = thresholds_.window_min * math::kSecondsPerMinute;
  while (!window_.empty() && window_.front().t_s + window_s - kSameInstantS <= sample.t_s) {
    const Entry& k = window_.front();
    const double t_end = k.t_s + window_s;
    const auto it = std::lower_bound(window_.begin(), window_.end(), t_end - kSameInstantS,
                                     [](const Entry& e, double t) { return e.t_s < t; });
    const bool sunlit_throughout = it->dark_through - k.dark_through + (k.sunlit ? 0 : 1) == 0;
    if (sunlit_throughout) {
      const double cum_end = it == window_.begin()
                                 ? it->cum_deg
                                 : cumulative_angle_at(std::prev(it)->t_s, std::prev(it)->cum_deg, it->t_s, it->cum_deg, t_end);
      const RateWindow w{k.t_s, (cum_end - k.cum_deg) / thresholds_.window_min};
      rate_.defined_window(w);
      done.push_back({w.t_start_s, w.avg_rate_deg_per_min});
    } else {
      rate_.undefined_window();
      done.push_back({k.t_s, std::nullopt});
    }
    window_.pop_front();
  }
  return done;
}

std::optional<double> SsvMonitor::projected_window_avg(double lookahead_min) const {
  if (!last_ || !last_rate_ || window_.empty() || !last_->sunlit || !(lookahead_min >= 0.0) ||
      !(lookahead_min < thresholds_.window_min))
    return std::nullopt;
  const double t_start = last_->t_s - (thresholds_.window_min - lookahead_min) * math::kSecondsPerMinute;
  if (window_.front().t_s > t_start + kSameInstantS) return std::nullopt;  // began before the accumulation
  const auto it = std::lower_bound(window_.begin(), window_.end(), t_start - kSameInstantS,
                                   [](const Entry& e, double t) { return e.t_s < t; });
  // The sample at or before the window's start must be sunlit too (the interval after it lies in the window).
  const auto first = (it != window_.begin() && it->t_s > t_start + kSameInstantS) ? std::prev(it) : it;
  if (dark_count_ - first->dark_through + (first->sunlit ? 0 : 1) != 0) return std::nullopt;
  const double cum_start = it == first ? it->cum_deg : cumulative_angle_at(first->t_s, first->cum_deg, it->t_s, it->cum_deg, t_start);
  return (last_cum_deg_ - cum_start + *last_rate_ * lookahead_min) / thresholds_.window_min;
}

double SsvMonitor::max_cone_dwell_min() const { return report_dwell().max_cone_dwell_min; }

SsvReport SsvMonitor::report_dwell() const {
  SsvReport r;
  write_dwell(r, thresholds_, *grid_, best_ns_, best_index_, axis_ns_);
  return r;
}

SsvReport SsvMonitor::report() const {
  SsvReport r = report_dwell();
  rate_.write_to(r);
  return r;
}

}  // namespace gnc::thermal
