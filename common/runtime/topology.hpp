#pragma once
// The one place that says who talks to whom: deploy/graph/topology.json. Services check every endpoint they
// create against their entry (ServiceRuntime), tests check the docs against it, the security permissions are
// generated from it.
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace gnc::runtime {

struct TopologyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ParticipantTopology {
  std::set<std::string> reads;
  std::set<std::string> writes;
  std::vector<std::string> lockstep_required;  // clock master only: peers every tick waits for
  std::vector<std::string> lockstep_optional;  // waited for while alive and synced
  // Observers the clock may not outrun by more than this many ticks (key lockstep.paced_by: the flight recorder,
  // whose progress is the sim time on its health): waited for while alive, like an optional peer.
  std::map<std::string, std::uint64_t> lockstep_paced_by;
  // Reads without answering anything (the recorder): no writer waits for it, no command is acked by it.
  bool observer = false;
};

struct Topology {
  std::set<std::string> topics;
  std::map<std::string, ParticipantTopology> participants;
  // The domains a recording may be replayed on (key "replay"): the replay identity may write every topic there and
  // nowhere else. Empty (min > max) when the file has no "replay" key.
  int replay_domain_min = 1, replay_domain_max = 0;
  // Throws TopologyError when `participant` has no entry.
  const ParticipantTopology& of(const std::string& participant) const;
  // The services that read `topic` and answer it: every participant but the ground tools' entry (which may or may
  // not run) and the observers.
  std::set<std::string> services_reading(const std::string& topic) const;
  // The observers that read `topic` (they may or may not run).
  std::set<std::string> observers_reading(const std::string& topic) const;
};

std::string default_topology_path();  // $GNC_TOPOLOGY if set, else <prefix>/share/iss-gnc/graph/topology.json
// Throws TopologyError naming the file and the key for anything malformed (unknown topic in a list, ...).
Topology load_topology(const std::string& path);

}  // namespace gnc::runtime
