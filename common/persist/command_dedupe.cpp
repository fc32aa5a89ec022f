#include "persist/command_dedupe.hpp"

#include <stdexcept>

namespace gnc::persist {

CommandDedupe::CommandDedupe(std::size_t capacity) : capacity_(capacity) {
  if (capacity_ == 0) throw std::invalid_argument("command dedupe: capacity must be >= 1");
  seen_.reserve(capacity_ + 1);  // no rehash once full: memory stays flat
}

bool CommandDedupe::first_time(const std::string& id) {
  if (!seen_.insert(id).second) return false;
  order_.push_back(id);
  if (order_.size() > capacity_) {
    seen_.erase(order_.front());
    order_.pop_front();
  }
  return true;
}

nlohmann::json CommandDedupe::to_json() const {
  return {{"capacity", capacity_}, {"ids", nlohmann::json(order_)}};
}

CommandDedupe CommandDedupe::from_json(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("capacity") || !j.contains("ids"))
    throw std::invalid_argument("command dedupe: expected an object with 'capacity' and 'ids'");
  const nlohmann::json& cap = j.at("capacity");
  if (!cap.is_number_unsigned() || cap.get<std::size_t>() == 0)
    throw std::invalid_argument("command dedupe: 'capacity' must be a positive integer");
  const nlohmann::json& ids = j.at("ids");
  if (!ids.is_array()) throw std::invalid_argument("command dedupe: 'ids' must be an array");
  CommandDedupe d(cap.get<std::size_t>());
  if (ids.size() > d.capacity_)
    throw std::invalid_argument("command dedupe: " + std::to_string(ids.size()) + " ids exceed the capacity " +
                                std::to_string(d.capacity_));
  for (const auto& id : ids) {
    if (!id.is_string()) throw std::invalid_argument("command dedupe: ids must be strings");
    if (!d.first_time(id.get<std::string>()))
      throw std::invalid_argument("command dedupe: id '" + id.get<std::string>() + "' listed twice");
  }
  return d;
}

}  // namespace gnc::persist
