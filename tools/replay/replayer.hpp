#pragma once
// gnc-replay: republishes a flight recording (docs/recording.md, "Replay") on a replay domain, at its sim timing
// scaled by a speed or as fast as possible, so that gnc-ground watch (and any viewer) can review a past run as if
// live. It authenticates as the `replay` identity, which may write every topic but only on the replay domains of the
// topology: a replay can never reach the flight domain, where it would command the station.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "bus/security.hpp"

namespace gnc::replay {

struct ReplayOptions {
  std::string recording;
  int domain_id = 0;
  std::string profiles;
  bus::BusSecurity security;
  double speed = 1.0;                 // sim seconds per wall second
  bool as_fast_as_possible = false;
  std::vector<std::string> topics;    // empty: every recorded topic
  double from_sim_s = -1e300, to_sim_s = 1e300;
  double wait_readers_s = 10.0;       // wall seconds to wait for a first reader before replaying
};

struct ReplaySummary {
  std::map<std::string, std::uint64_t> published, failed;  // by topic
  double sim_start_s = 0.0, sim_end_s = 0.0, wall_s = 0.0;
  bool interrupted = false;
};

// Throws std::invalid_argument for bad input (a file that is not a recording, an unknown topic, a domain outside the
// replay domains); bus::BusError for the participant.
ReplaySummary replay(const ReplayOptions& options);

}  // namespace gnc::replay
