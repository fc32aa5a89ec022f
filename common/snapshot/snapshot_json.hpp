#pragma once
// Pieces of a core's state snapshot as JSON. Doubles are written by nlohmann's shortest round-trip form, so a
// dump → parse cycle gives them back bit for bit (the snapshot tests check it). Readers throw
// std::invalid_argument naming the field; restores parse everything before changing a core.
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "math/rotation.hpp"

namespace gnc::snapshot {

// {"schema": schema, "version": version}: every snapshot starts with these two keys.
inline nlohmann::json header(std::string_view schema, int version) {
  return {{"schema", schema}, {"version", version}};
}

// Throws std::invalid_argument unless `j` is an object of this schema and version.
inline void check_header(const nlohmann::json& j, std::string_view schema, int version) {
  if (!j.is_object()) throw std::invalid_argument(std::string(schema) + " snapshot: not a JSON object");
  const auto s = j.find("schema");
  const auto v = j.find("version");
  if (s == j.end() || !s->is_string() || v == j.end() || !v->is_number_integer())
    throw std::invalid_argument(std::string(schema) + " snapshot: no schema/version header");
  if (s->get<std::string>() != schema || v->get<int>() != version)
    throw std::invalid_argument(std::string(schema) + " snapshot: found schema " + s->get<std::string>() + " version " +
                                std::to_string(v->get<int>()) + ", expected " + std::string(schema) + " version " +
                                std::to_string(version));
}

inline const nlohmann::json& field(const nlohmann::json& j, std::string_view key) {
  const auto it = j.find(key);
  if (it == j.end()) throw std::invalid_argument("snapshot: missing key '" + std::string(key) + "'");
  return *it;
}

// A finite number (an integer in the JSON is accepted: the writer prints 2.0 as 2.0, other writers may not).
inline double finite_number(const nlohmann::json& j, std::string_view key) {
  const nlohmann::json& v = field(j, key);
  if (!v.is_number()) throw std::invalid_argument("snapshot: '" + std::string(key) + "' is not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw std::invalid_argument("snapshot: '" + std::string(key) + "' is not finite");
  return x;
}

template <class T>
T value(const nlohmann::json& j, std::string_view key) {
  try {
    return field(j, key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("snapshot: '" + std::string(key) + "': " + e.what());
  }
}

inline nlohmann::json vec3(const math::Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline nlohmann::json quat(const math::Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }  // scalar first

inline math::Vec3 vec3_from(const nlohmann::json& j, std::string_view key) {
  const nlohmann::json& v = field(j, key);
  if (!v.is_array() || v.size() != 3) throw std::invalid_argument("snapshot: '" + std::string(key) + "' is not 3 numbers");
  math::Vec3 out;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number()) throw std::invalid_argument("snapshot: '" + std::string(key) + "' is not 3 numbers");
    out[i] = v[i].get<double>();
  }
  if (!out.allFinite()) throw std::invalid_argument("snapshot: '" + std::string(key) + "' is not finite");
  return out;
}

// A unit quaternion (within 1e-6, the tolerance the cores accept), scalar first.
inline math::Quat quat_from(const nlohmann::json& j, std::string_view key) {
  const nlohmann::json& v = field(j, key);
  if (!v.is_array() || v.size() != 4) throw std::invalid_argument("snapshot: '" + std::string(key) + "' is not 4 numbers");
  double c[4];
  for (int i = 0; i < 4; ++i) {
    if (!v[i].is_number()) throw std::invalid_argument("snapshot: '" + std::string(key) + "' is not 4 numbers");
    c[i] = v[i].get<double>();
  }
  if (!math::is_unit_quaternion(c[0], c[1], c[2], c[3], 1e-6))
    throw std::invalid_argument("snapshot: '" + std::string(key) + "' is not a unit quaternion");
  return math::Quat(c[0], c[1], c[2], c[3]);
}

}  // namespace gnc::snapshot
