#pragma once
// The trajectory a recording says was flown (docs/recording.md): for each tick, the actuator's attitude/state
// (attitude, body rate, applied torque) joined with the ephemeris/state of the same tick (position, velocity, sun,
// sunlit), as rows of the trajectory CSV that `gnc-analyze ssv` screens. A maneuver is the ticks whose attitude
// state tracks its command id: the span the thermal monitor accumulates that maneuver's SSV metrics over. Only the
// owners' samples count (attitude/state from gnc-actuator-sim, ephemeris/state from gnc-ephemeris, by authenticated
// participant; on an insecure recording by the header's source): a forged sample is in the recording, not in the
// flown trajectory.
#include <cstdint>
#include <string>
#include <vector>

#include "recording/recording.hpp"
#include "trajectory/sample.hpp"

namespace gnc::recording {

struct FlownTrajectory {
  trajectory::Trajectory samples;
  std::uint64_t first_tick = 0, last_tick = 0;
  // Ticks in [first_tick, last_tick] without both an attitude and an ephemeris sample (a gap in the recording).
  std::uint64_t missing_ticks = 0;
};

// The command ids the actuator tracked, in the order they were first flown ("" = safe hold is left out).
std::vector<std::string> flown_command_ids(Reader& recording);

// The ticks of `maneuver_id` (every tick when empty). Throws std::invalid_argument when fewer than two ticks match,
// naming the maneuvers the recording holds.
FlownTrajectory flown_trajectory(Reader& recording, const std::string& maneuver_id);

}  // namespace gnc::recording
