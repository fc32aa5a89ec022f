#pragma once
// The command ids a service has seen, bounded: a resent ground command is recognised and not executed again,
// also across a restart (the set is part of the service's checkpoint). The oldest id is forgotten first (FIFO):
// ids are resent within seconds to minutes, so the last `capacity` ids are what matters.
#include <cstddef>
#include <deque>
#include <string>
#include <unordered_set>

#include <nlohmann/json.hpp>

namespace gnc::persist {

class CommandDedupe {
 public:
  static constexpr std::size_t kDefaultCapacity = 10000;

  // Throws std::invalid_argument for a capacity of 0.
  explicit CommandDedupe(std::size_t capacity = kDefaultCapacity);

  // True (and remembered, evicting the oldest id when full) the first time `id` is seen; false for a resend.
  bool first_time(const std::string& id);
  bool contains(const std::string& id) const { return seen_.count(id) != 0; }
  std::size_t size() const { return order_.size(); }
  std::size_t capacity() const { return capacity_; }

  // {"capacity": N, "ids": [oldest, ..., newest]}
  nlohmann::json to_json() const;
  // Throws std::invalid_argument for a malformed object, a non-string or duplicate id, or more ids than the
  // capacity. The result is the same set with the same eviction order.
  static CommandDedupe from_json(const nlohmann::json& j);

 private:
  std::size_t capacity_;
  std::deque<std::string> order_;  // oldest first
  std::unordered_set<std::string> seen_;
};

}  // namespace gnc::persist
