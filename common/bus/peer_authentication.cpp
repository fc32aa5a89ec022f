#include "bus/peer_authentication.hpp"

namespace gnc::bus {

using eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;

void PeerAuthentication::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*, ParticipantDiscoveryInfo&& info) {
  const auto prefix = info.info.m_guid.guidPrefix;
  std::lock_guard lock(mutex_);
  switch (info.status) {
    case ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT: {
      // Called before the handshake starts; a peer without credentials is refused right after.
      auto [it, fresh] = peers_.try_emplace(prefix);
      if (fresh) it->second = Peer{info.info.m_participantName.to_string(), Clock::now(), State::kPending};
      break;
    }
    case ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
    case ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
      peers_.erase(prefix);
      break;
    case ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT:
      break;
  }
}

void PeerAuthentication::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*, ParticipantAuthenticationInfo&& info) {
  std::lock_guard lock(mutex_);
  auto& peer = peers_[info.guid.guidPrefix];
  if (peer.discovered == Clock::time_point{}) peer.discovered = Clock::now();
  if (info.status == ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
    peer.state = State::kAuthenticated;
  } else {
    if (peer.state != State::kRefused) ++refused_;
    peer.state = State::kRefused;
  }
}

std::vector<PeerAuthentication::Pending> PeerAuthentication::pending(double older_than_s) const {
  const auto now = Clock::now();
  std::vector<Pending> out;
  std::lock_guard lock(mutex_);
  for (const auto& [prefix, peer] : peers_) {
    const double waiting_s = std::chrono::duration<double>(now - peer.discovered).count();
    if (peer.state == State::kPending && waiting_s >= older_than_s) out.push_back({peer.name, waiting_s});
  }
  return out;
}

std::size_t PeerAuthentication::authenticated() const {
  std::lock_guard lock(mutex_);
  std::size_t n = 0;
  for (const auto& [prefix, peer] : peers_) n += peer.state == State::kAuthenticated;
  return n;
}

std::string PeerAuthentication::name_of(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const {
  std::lock_guard lock(mutex_);
  const auto it = peers_.find(prefix);
  return it == peers_.end() ? std::string() : it->second.name;
}

std::size_t PeerAuthentication::refused() const {
  std::lock_guard lock(mutex_);
  return refused_;
}

std::set<std::string> PeerAuthentication::present() const {
  std::lock_guard lock(mutex_);
  std::set<std::string> out;
  for (const auto& [prefix, peer] : peers_)
    if (peer.state != State::kRefused && !peer.name.empty()) out.insert(peer.name);
  return out;
}

}  // namespace gnc::bus
