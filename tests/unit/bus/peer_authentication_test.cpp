// PeerAuthentication follows Fast DDS's discovery and authentication callbacks, driven here directly (no
// participant): a discovered peer is pending until it is authorised or refused, and forgotten when it leaves.
#include "bus/peer_authentication.hpp"

#include <gtest/gtest.h>

#include <fastdds/rtps/attributes/RTPSParticipantAllocationAttributes.hpp>
#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>

namespace {

using eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
using eprosima::fastrtps::rtps::ParticipantProxyData;
using gnc::bus::PeerAuthentication;

struct Peer {
  ParticipantProxyData data{eprosima::fastrtps::rtps::RTPSParticipantAllocationAttributes{}};
  Peer(std::uint8_t id, const char* name) {
    data.m_guid.guidPrefix.value[0] = id;
    data.m_participantName = name;
  }
  void discovery(PeerAuthentication& auth, ParticipantDiscoveryInfo::DISCOVERY_STATUS status) const {
    ParticipantDiscoveryInfo info(data);
    info.status = status;
    auth.on_participant_discovery(nullptr, std::move(info));
  }
  void authentication(PeerAuthentication& auth, ParticipantAuthenticationInfo::AUTHENTICATION_STATUS status) const {
    ParticipantAuthenticationInfo info;
    info.status = status;
    info.guid = data.m_guid;
    auth.onParticipantAuthentication(nullptr, std::move(info));
  }
};

TEST(PeerAuthentication, DiscoveredPeerIsPendingUntilAuthorised) {
  PeerAuthentication auth;
  const Peer clock(1, "gnc-ephemeris");
  clock.discovery(auth, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  const auto pending = auth.pending(0.0);
  ASSERT_EQ(pending.size(), 1u);
  EXPECT_EQ(pending[0].name, "gnc-ephemeris");
  EXPECT_TRUE(auth.pending(3600.0).empty()) << "just discovered: not waiting for an hour";
  clock.authentication(auth, ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT);
  EXPECT_TRUE(auth.pending(0.0).empty());
  EXPECT_EQ(auth.authenticated(), 1u);
  EXPECT_EQ(auth.refused(), 0u);
}

TEST(PeerAuthentication, RefusedPeerIsCountedNotPending) {
  PeerAuthentication auth;
  const Peer rogue(2, "intruder");
  rogue.discovery(auth, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  rogue.authentication(auth, ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT);
  EXPECT_TRUE(auth.pending(0.0).empty());
  EXPECT_EQ(auth.refused(), 1u);
  EXPECT_EQ(auth.authenticated(), 0u);
}

TEST(PeerAuthentication, PeerThatLeavesIsForgottenAndRediscoveryDoesNotResetItsClock) {
  PeerAuthentication auth;
  const Peer a(3, "gnc-actuator-sim"), b(4, "gnc-thermal-monitor");
  a.discovery(auth, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  b.discovery(auth, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  a.discovery(auth, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);  // announced again: still the same wait
  EXPECT_EQ(auth.pending(0.0).size(), 2u);
  a.discovery(auth, ParticipantDiscoveryInfo::DROPPED_PARTICIPANT);
  b.discovery(auth, ParticipantDiscoveryInfo::REMOVED_PARTICIPANT);
  EXPECT_TRUE(auth.pending(0.0).empty());
}

}  // namespace
