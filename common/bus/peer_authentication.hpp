#pragma once
// Which discovered participants have finished DDS-Security authentication with this one. Fast DDS 2.9.1 can leave
// a pair that never authenticates (docs/security.md, "Discovery through one socket"); the bus listens to the
// participant's discovery and authentication callbacks so that a stalled pair is seen, named and reported on
// health instead of showing only as a silent endpoint that never matches.
#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

namespace gnc::bus {

class PeerAuthentication : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  using Clock = std::chrono::steady_clock;

  struct Pending {
    std::string name;     // the peer participant's name (a service name, gnc-ground, ...)
    double waiting_s;     // since it was discovered
  };

  // Peers discovered at least `older_than_s` ago whose authentication has neither succeeded nor failed.
  std::vector<Pending> pending(double older_than_s) const;
  std::size_t authenticated() const;
  // The name a discovered peer announced ("" if unknown): who is behind a matched endpoint's GUID prefix.
  std::string name_of(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;
  std::size_t refused() const;  // peers whose authentication failed (no or foreign credentials)
  // The names of the discovered peers not refused (authenticated or still authenticating): who is on the domain.
  std::set<std::string> present() const;

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant* participant,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

 private:
  enum class State { kPending, kAuthenticated, kRefused };
  struct Peer {
    std::string name;
    Clock::time_point discovered;
    State state = State::kPending;
  };
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, Peer> peers_;
  std::size_t refused_ = 0;
};

}  // namespace gnc::bus
