#pragma once
// Samples a service refused, counted by topic and reason for system/health. Counted from DDS threads (a sample is
// checked before it is queued for the logic thread) and read by the logic loop, hence the lock.
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gnc::runtime {

struct RefusalCount {
  std::string topic;
  std::string reason;
  std::uint64_t count = 0;
};

class RefusalCounts {
 public:
  // Counts one refusal. Returns true when this one is worth a log line: the 1st, 10th, 100th, ... of its topic
  // and reason, so a flood of forged samples costs a handful of lines.
  bool count(std::string_view topic, std::string_view reason);
  std::uint64_t total() const;
  // Every (topic, reason) with its count, most frequent first.
  std::vector<RefusalCount> by_reason() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, std::string>, std::uint64_t> counts_;
  std::uint64_t total_ = 0;
};

// At most `max_rows` of `rows` (most frequent first) for a bounded message: the most frequent pairs as they are, and
// the rest folded into one "other reasons" row per topic, so that every topic's total stays exact (a reader of the
// health sums a topic's rows). Needs max_rows >= the number of distinct topics.
std::vector<RefusalCount> fit_refusals(const std::vector<RefusalCount>& rows, std::size_t max_rows);

}  // namespace gnc::runtime
