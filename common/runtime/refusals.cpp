#include "runtime/refusals.hpp"

#include <algorithm>
#include <map>
#include <set>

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

std::vector<RefusalCount> fit_refusals(const std::vector<RefusalCount>& rows, std::size_t max_rows) {
  if (rows.size() <= max_rows) return rows;
  // Keep the first `kept` rows; the topics of the others each need one folded row.
  const auto folded_topics = [&](std::size_t kept) {
    std::set<std::string> topics;
    for (std::size_t i = kept; i < rows.size(); ++i) topics.insert(rows[i].topic);
    return topics.size();
  };
  std::size_t kept = max_rows;
  while (kept > 0 && kept + folded_topics(kept) > max_rows) --kept;
  std::vector<RefusalCount> out(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(kept));
  std::map<std::string, std::uint64_t> other;
  for (std::size_t i = kept; i < rows.size(); ++i) other[rows[i].topic] += rows[i].count;
  for (const auto& [topic, n] : other) out.push_back({topic, "other reasons", n});
  return out;
}

}  // namespace gnc::runtime
