#include "runtime/refusals.hpp"

#include <algorithm>

namespace gnc::runtime {

bool RefusalCounts::count(std::string_view topic, std::string_view reason) {
  std::lock_guard lock(mutex_);
  ++total_;
  const std::uint64_t n = ++counts_[{std::string(topic), std::string(reason)}];
  std::uint64_t power = 1;
  while (power < n) power *= 10;
  return power == n;
}

std::uint64_t RefusalCounts::total() const {
  std::lock_guard lock(mutex_);
  return total_;
}

std::vector<RefusalCount> RefusalCounts::by_reason() const {
  std::vector<RefusalCount> out;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [key, n] : counts_) out.push_back({key.first, key.second, n});
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.count > b.count; });
  return out;
}

}  // namespace gnc::runtime
