#pragma once
// The console's live stream, shared between its logic thread (which publishes what the model shows, ~4 times a
// wall second) and the HTTP threads (one per browser, each with its own cursor): Server-Sent Events messages built
// from already serialized JSON, so a browser costs a string copy, not a model walk. A new connection gets a
// `snapshot` (every chart point so far); after that each `update` carries only the points appended since its
// previous message, and the predicted curve only when it changed (docs/console.md).
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace gnc::services {

class LiveFeed {
 public:
  explicit LiveFeed(std::size_t point_capacity) : capacity_(point_capacity) {}

  struct Publication {
    std::string state;                   // a JSON object (the model's state)
    std::uint64_t series_generation = 0;
    std::vector<std::string> new_points; // JSON arrays, appended in order
    std::optional<std::string> predicted;  // JSON (object or null), when it changed
  };
  void publish(Publication p);
  // Wakes every waiting connection for good (shutdown).
  void close();

  struct Cursor {
    bool started = false;
    std::uint64_t version = 0, generation = 0, next_point = 0, predicted_version = 0;
  };
  // The next SSE message for this connection: the snapshot at once for a new one, else an update once something
  // was published after the cursor, or nothing after `wait`. Empty and closed() after close().
  std::optional<std::string> next_message(Cursor& cursor, std::chrono::milliseconds wait);
  bool closed() const;
  // The whole current view as one JSON object (GET /api/state).
  std::string snapshot_json() const;

 private:
  std::string compose(const Cursor& cursor, bool snapshot) const;

  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  bool closed_ = false;
  std::uint64_t version_ = 0, generation_ = 0, first_point_ = 0, predicted_version_ = 0;
  std::string state_ = "{}", predicted_ = "null";
  std::deque<std::string> points_;
};

}  // namespace gnc::services
