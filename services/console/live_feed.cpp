#include "live_feed.hpp"

namespace gnc::services {

void LiveFeed::publish(Publication p) {
  {
    std::lock_guard lock(mutex_);
    if (p.series_generation != generation_) {
      generation_ = p.series_generation;
      points_.clear();
      first_point_ = 0;
    }
    for (auto& point : p.new_points) points_.push_back(std::move(point));
    while (points_.size() > capacity_) {
      points_.pop_front();
      ++first_point_;
    }
    state_ = std::move(p.state);
    if (p.predicted) {
      predicted_ = std::move(*p.predicted);
      ++predicted_version_;
    }
    ++version_;
  }
  changed_.notify_all();
}

void LiveFeed::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool LiveFeed::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

std::string LiveFeed::compose(const Cursor& cursor, bool snapshot) const {
  const bool reset = !snapshot && cursor.generation != generation_;
  const std::uint64_t from = snapshot || reset ? first_point_ : std::max(cursor.next_point, first_point_);
  std::string out = state_.substr(0, state_.size() - 1);  // the object without its closing brace
  if (out.size() > 1) out += ',';
  out += "\"series\":[";
  for (std::uint64_t i = from; i < first_point_ + points_.size(); ++i) {
    if (i != from) out += ',';
    out += points_[i - first_point_];
  }
  out += "],\"series_reset\":";
  out += reset ? "true" : "false";
  if (snapshot || cursor.predicted_version != predicted_version_) out += ",\"predicted\":" + predicted_;
  out += '}';
  return out;
}

std::optional<std::string> LiveFeed::next_message(Cursor& cursor, std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  const bool snapshot = !cursor.started;
  if (!snapshot) changed_.wait_for(lock, wait, [&] { return closed_ || version_ != cursor.version; });
  if (closed_ || (!snapshot && version_ == cursor.version)) return std::nullopt;
  std::string message = std::string("event: ") + (snapshot ? "snapshot" : "update") + "\ndata: " + compose(cursor, snapshot) + "\n\n";
  cursor = {true, version_, generation_, first_point_ + points_.size(), predicted_version_};
  return message;
}

std::string LiveFeed::snapshot_json() const {
  std::lock_guard lock(mutex_);
  return compose(Cursor{}, true);
}

}  // namespace gnc::services
