#pragma once
// Which finished keyed instances (acks of ended commands, pruned alarms, delivered strategies) a transient-local
// writer still keeps for late joiners. The writer's history is bounded by max_instances; this keeps the newest
// `retention` finished keys and names the ones to unregister, oldest first, so that bound is never reached by a
// long run. Instances still in progress are never counted here (they must stay visible).
#include <cstddef>
#include <deque>
#include <string>
#include <unordered_set>
#include <vector>

namespace gnc::runtime {

class FinishedInstances {
 public:
  explicit FinishedInstances(std::size_t retention) : retention_(retention) {}

  // Marks `key` finished (again: no effect) and returns the keys that fall out of retention.
  std::vector<std::string> finish(const std::string& key) {
    std::vector<std::string> evicted;
    if (!members_.insert(key).second) return evicted;
    order_.push_back(key);
    while (order_.size() > retention_) {
      evicted.push_back(order_.front());
      members_.erase(order_.front());
      order_.pop_front();
    }
    return evicted;
  }
  // A key in progress again (e.g. a re-opened alarm) is no longer finished.
  void reopen(const std::string& key) {
    if (members_.erase(key) == 0) return;
    for (auto it = order_.begin(); it != order_.end(); ++it)
      if (*it == key) {
        order_.erase(it);
        break;
      }
  }
  std::size_t size() const { return order_.size(); }
  std::size_t retention() const { return retention_; }

 private:
  std::size_t retention_;
  std::deque<std::string> order_;
  std::unordered_set<std::string> members_;
};

}  // namespace gnc::runtime
