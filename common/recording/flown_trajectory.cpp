#include "recording/flown_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "bus/topics.hpp"
#include "bus/wire_math.hpp"
#include "gnc_attitude.h"
#include "gnc_ephemeris.h"
#include "recording/cdr_decode.hpp"

namespace gnc::recording {
namespace {

const std::string kAttitude(bus::kAttitudeState.name);
const std::string kEphemeris(bus::kEphemerisState.name);

// Only the services that own a stream fly the vehicle: a sample from another participant (a forger) is not part of
// the flown trajectory. On an insecure bus nobody is authenticated and the header's source is all there is.
bool from_owner(const Message& m, const std::string& source, const std::string& owner) {
  return m.writer_participant == owner || (m.writer_participant.empty() && source == owner);
}

}  // namespace

std::vector<std::string> flown_command_ids(Reader& recording) {
  std::vector<std::string> ids;
  recording.for_each(kAttitude, [&](const Message& m) {
    const auto a = decode_cdr<gnc::AttitudeState>(m.data);
    if (!from_owner(m, a.header().source().to_string(), "gnc-actuator-sim")) return;
    const auto id = a.command_id().to_string();
    if (!id.empty() && std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  });
  return ids;
}

FlownTrajectory flown_trajectory(Reader& recording, const std::string& maneuver_id) {
  // The first sample of each tick: a restarted writer may repeat ticks from its history.
  std::map<std::uint64_t, gnc::AttitudeState> attitude;
  recording.for_each(kAttitude, [&](const Message& m) {
    auto a = decode_cdr<gnc::AttitudeState>(m.data);
    if (!from_owner(m, a.header().source().to_string(), "gnc-actuator-sim")) return;
    if (maneuver_id.empty() || a.command_id().to_string() == maneuver_id) attitude.try_emplace(a.header().stamp().tick(), std::move(a));
  });
  const auto too_short = [&] {
    std::string known;
    for (const auto& id : flown_command_ids(recording)) known += (known.empty() ? "" : ", ") + id;
    return std::invalid_argument((maneuver_id.empty() ? std::string("the recording") : "maneuver '" + maneuver_id + "'") +
                                 " has fewer than two recorded ticks with attitude and ephemeris (maneuvers flown: " +
                                 (known.empty() ? std::string("none") : known) + ")");
  };
  if (attitude.size() < 2) throw too_short();
  const std::uint64_t first = attitude.begin()->first, last = attitude.rbegin()->first;
  std::map<std::uint64_t, gnc::EphemerisState> ephemeris;
  recording.for_each(kEphemeris, [&](const Message& m) {
    if (m.tick < first || m.tick > last) return;
    auto e = decode_cdr<gnc::EphemerisState>(m.data);
    if (!from_owner(m, e.header().source().to_string(), "gnc-ephemeris")) return;
    ephemeris.try_emplace(e.header().stamp().tick(), std::move(e));
  });
  FlownTrajectory out;
  out.first_tick = first;
  out.last_tick = last;
  for (const auto& [tick, a] : attitude) {
    const auto e = ephemeris.find(tick);
    if (e == ephemeris.end()) continue;
    trajectory::TrajectorySample s;
    s.t_s = e->second.header().stamp().t_s();
    if (!std::isfinite(s.t_s) || (!out.samples.empty() && s.t_s <= out.samples.back().t_s)) continue;  // sim time must increase
    s.q_B_I = bus::from_wire(a.q_B_I());
    s.w_B = bus::from_wire(a.w_B());
    s.tau_B = bus::from_wire(a.tau_applied_B());
    s.r_I = bus::from_wire(e->second.r_I());
    s.v_I = bus::from_wire(e->second.v_I());
    s.sun_I = bus::from_wire(e->second.sun_I());
    s.sunlit = e->second.sunlit();
    out.samples.push_back(s);
  }
  if (out.samples.size() < 2) throw too_short();
  out.missing_ticks = (last - first + 1) - out.samples.size();
  return out;
}

}  // namespace gnc::recording
