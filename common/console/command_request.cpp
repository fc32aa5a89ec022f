#include "console/command_request.hpp"

#include <cmath>
#include <set>

#include "frames/attitude_arg.hpp"

namespace gnc::console {
namespace {

using nlohmann::json;

const std::set<std::string> kKnownFields = {"kind", "attitude", "to", "algorithm", "duration_min", "start", "accept_ssv", "alarm_id", "all"};

std::string string_field(const json& r, const char* key, const std::string& fallback, std::size_t max_chars) {
  if (!r.contains(key) || r[key].is_null()) return fallback;
  if (!r[key].is_string()) throw CommandRequestError(std::string("'") + key + "' must be a string");
  const auto value = r[key].get<std::string>();
  if (value.size() > max_chars)
    throw CommandRequestError(std::string("'") + key + "' is longer than " + std::to_string(max_chars) + " characters");
  return value;
}

std::string attitude_field(const json& r, const char* key, std::size_t max_chars) {
  const auto value = string_field(r, key, "", max_chars);
  if (value.empty()) return value;
  try {
    return frames::parse_attitude(value).text;
  } catch (const std::invalid_argument& e) {
    throw CommandRequestError(std::string("'") + key + "': " + e.what());
  }
}

bool bool_field(const json& r, const char* key) {
  if (!r.contains(key) || r[key].is_null()) return false;
  if (!r[key].is_boolean()) throw CommandRequestError(std::string("'") + key + "' must be true or false");
  return r[key].get<bool>();
}

// The start grammar of gnc-ground: now | orbit-noon | t=S (S sim seconds, finite, >= 0).
std::string start_field(const json& r) {
  const auto start = string_field(r, "start", "now", 32);
  if (start == "now" || start == "orbit-noon") return start;
  if (start.rfind("t=", 0) == 0) {
    std::size_t used = 0;
    double t = NAN;
    try {
      t = std::stod(start.substr(2), &used);
    } catch (const std::exception&) {
    }
    if (used == start.size() - 2 && std::isfinite(t) && t >= 0.0) return start;
  }
  throw CommandRequestError("'start' must be now, orbit-noon or t=SECONDS, not '" + start + "'");
}

}  // namespace

gnc::GroundCommand command_from_request(const json& r, const std::string& command_id) {
  if (!r.is_object()) throw CommandRequestError("the request must be a JSON object");
  for (const auto& [key, value] : r.items())
    if (!kKnownFields.contains(key)) throw CommandRequestError("unknown field '" + key + "'");
  const auto kind = string_field(r, "kind", "", 16);
  gnc::GroundCommand c;
  c.command_id(command_id);
  if (kind == "hold") {
    c.kind(gnc::GROUND_HOLD);
    c.to_attitude(attitude_field(r, "attitude", 64));
  } else if (kind == "abort") {
    c.kind(gnc::GROUND_ABORT);
  } else if (kind == "maneuver") {
    c.kind(gnc::GROUND_MANEUVER);
    c.to_attitude(attitude_field(r, "to", 64));
    if (c.to_attitude().size() == 0) throw CommandRequestError("'to' is required for a maneuver");
    const auto algorithm = string_field(r, "algorithm", "eigenaxis", 16);
    if (algorithm != "eigenaxis" && algorithm != "opm" && algorithm != "tcopm")
      throw CommandRequestError("'algorithm' must be eigenaxis, opm or tcopm, not '" + algorithm + "'");
    c.algorithm(algorithm);
    if (!r.contains("duration_min") || !r["duration_min"].is_number())
      throw CommandRequestError("'duration_min' (a number of minutes) is required for a maneuver");
    const double duration = r["duration_min"].get<double>();
    if (!std::isfinite(duration) || duration <= 0.0 || duration > 24.0 * 60.0)
      throw CommandRequestError("'duration_min' must be within (0, 1440] minutes");
    c.duration_min(duration);
    c.start(start_field(r));
    c.accept_ssv(bool_field(r, "accept_ssv"));
  } else if (kind == "ack_alarm") {
    c.kind(gnc::GROUND_ACK_ALARM);
    c.ack_all(bool_field(r, "all"));
    c.alarm_id(string_field(r, "alarm_id", "", 64));
    if (c.ack_all() == (c.alarm_id().size() > 0)) throw CommandRequestError("ack_alarm needs either 'alarm_id' or 'all': true");
  } else {
    throw CommandRequestError("'kind' must be hold, abort, maneuver or ack_alarm, not '" + kind + "'");
  }
  return c;
}

}  // namespace gnc::console
