#include "spacecraft/actuator_sim_snapshot.hpp"

#include <stdexcept>

#include "snapshot/snapshot_json.hpp"

namespace gnc::spacecraft {
namespace {

using nlohmann::json;
namespace snap = gnc::snapshot;

json command_json(const AttitudeCommand& c) {
  return {{"t_s", c.t_s}, {"q_B_I", snap::quat(c.q_B_I)}, {"w_B", snap::vec3(c.w_B)},
          {"wdot_B", snap::vec3(c.wdot_B)}, {"tau_ff_B", snap::vec3(c.tau_ff_B)}};
}

AttitudeCommand command_from(const json& j) {
  AttitudeCommand c;
  c.t_s = snap::finite_number(j, "t_s");
  c.q_B_I = snap::quat_from(j, "q_B_I");
  c.w_B = snap::vec3_from(j, "w_B");
  c.wdot_B = snap::vec3_from(j, "wdot_B");
  c.tau_ff_B = snap::vec3_from(j, "tau_ff_B");
  return c;
}

ActuatorMode mode_from(const std::string& s) {
  if (s == to_string(ActuatorMode::kTracking)) return ActuatorMode::kTracking;
  if (s == to_string(ActuatorMode::kSafeHold)) return ActuatorMode::kSafeHold;
  throw std::invalid_argument("snapshot: unknown mode '" + s + "'");
}

}  // namespace

json snapshot(const ActuatorSimCore& core) {
  const ActuatorSimState& s = core.state();
  json j = snap::header(kActuatorSimSnapshotSchema, kActuatorSimSnapshotVersion);
  j["t_s"] = s.t_s;
  j["q_B_I"] = snap::quat(s.q_B_I);
  j["w_B"] = snap::vec3(s.w_B);
  j["propellant_used_kg"] = s.propellant_used_kg;
  j["mode"] = std::string(to_string(s.mode));
  j["safe_hold_reason"] = s.safe_hold_reason;
  j["hold_q_B_L"] = s.hold_q_B_L ? snap::quat(*s.hold_q_B_L) : json(nullptr);
  j["active_command"] = s.active_command ? command_json(*s.active_command) : json(nullptr);
  json queued = json::array();
  for (const AttitudeCommand& c : core.queued_commands()) queued.push_back(command_json(c));
  j["queued_commands"] = std::move(queued);
  const auto latest = core.latest_accepted_t_s();
  j["latest_accepted_t_s"] = latest ? json(*latest) : json(nullptr);
  return j;
}

void restore(ActuatorSimCore& core, const json& j) {
  snap::check_header(j, kActuatorSimSnapshotSchema, kActuatorSimSnapshotVersion);
  try {
    ActuatorSimState s;
    s.t_s = snap::finite_number(j, "t_s");
    s.q_B_I = snap::quat_from(j, "q_B_I");
    s.w_B = snap::vec3_from(j, "w_B");
    s.propellant_used_kg = snap::finite_number(j, "propellant_used_kg");
    s.mode = mode_from(snap::value<std::string>(j, "mode"));
    s.safe_hold_reason = snap::value<std::string>(j, "safe_hold_reason");
    if (!snap::field(j, "hold_q_B_L").is_null()) s.hold_q_B_L = snap::quat_from(j, "hold_q_B_L");
    if (const json& a = snap::field(j, "active_command"); !a.is_null()) s.active_command = command_from(a);
    std::deque<AttitudeCommand> queued;
    const json& q = snap::field(j, "queued_commands");
    if (!q.is_array()) throw std::invalid_argument("snapshot: 'queued_commands' is not an array");
    for (const json& c : q) queued.push_back(command_from(c));
    std::optional<double> latest;
    if (!snap::field(j, "latest_accepted_t_s").is_null()) latest = snap::finite_number(j, "latest_accepted_t_s");
    core.restore(s, queued, latest);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(kActuatorSimSnapshotSchema) + " " + e.what());
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string(kActuatorSimSnapshotSchema) + " snapshot: " + e.what());
  }
}

}  // namespace gnc::spacecraft
