#include <array>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <gtest/gtest.h>

#include "bus/security.hpp"

namespace {

using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
using eprosima::fastdds::rtps::UDPv4TransportDescriptor;

struct Transports {
  int shm = 0;
  int udp = 0;
  std::uint32_t shm_queue = 0;
};

Transports transports_of(const gnc::bus::BusSecurity& security) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  gnc::bus::apply_security(security, qos);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  Transports t;
  for (const auto& d : qos.transport().user_transports) {
    if (auto shm = std::dynamic_pointer_cast<SharedMemTransportDescriptor>(d)) {
      ++t.shm;
      t.shm_queue = shm->port_queue_capacity();
    }
    if (std::dynamic_pointer_cast<UDPv4TransportDescriptor>(d)) ++t.udp;
  }
  return t;
}

TEST(TransportPolicy, ServicesUseSharedMemoryAndLoopbackUdp) {
  gnc::bus::BusSecurity s;
  s.insecure = true;
  s.shm_port_queue_capacity = 4096;
  const auto t = transports_of(s);
  EXPECT_EQ(t.shm, 1);
  EXPECT_EQ(t.udp, 1);
  EXPECT_EQ(t.shm_queue, 4096u);
}

TEST(TransportPolicy, ShortLivedToolsUseUdpOnly) {
  gnc::bus::BusSecurity s;
  s.insecure = true;
  s.shared_memory = false;
  s.shm_port_queue_capacity = 4096;  // ignored without shared memory
  const auto t = transports_of(s);
  EXPECT_EQ(t.shm, 0);
  EXPECT_EQ(t.udp, 1);
}

}  // namespace

namespace discovery {

using gnc::bus::BusSecurity;
using gnc::bus::SecurityConfigError;

TEST(DiscoveryServers, AddressesAreParsedOrRefusedWithTheReason) {
  const auto a = gnc::bus::parse_discovery_server("10.77.0.2:11812");
  EXPECT_EQ(a.ipv4, (std::array<unsigned char, 4>{10, 77, 0, 2}));
  EXPECT_EQ(a.port, 11812);
  const auto refused = [](const std::string& text, const std::string& why) {
    try {
      (void)gnc::bus::parse_discovery_server(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const SecurityConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << text << ": " << e.what();
    }
  };
  refused("10.77.0.2", "no port");
  refused("10.77.0:11811", "not an IPv4 address");
  refused("10.77.0.256:11811", "not an IPv4 address");
  refused("10.77.0.2x:11811", "not an IPv4 address");
  refused("host:11811", "not an IPv4 address");
  refused("10.77.0.2:", "port is not a number");
  refused("10.77.0.2:0", "out of range");
  refused("10.77.0.2:65536", "out of range");
}

// A client of every server, in server-id order: the server of `fastdds discovery -i N` answers under Fast DDS's
// default server prefix of N, "44.53.<N>.5f.45.50.52.4f.53.49.4d.41" (the prefix the tool prints at start).
TEST(DiscoveryServers, AnInsecureParticipantIsAClientOfEveryServer) {
  BusSecurity s;
  s.insecure = true;
  s.udp_interface = "10.77.0.2";
  s.discovery_servers = {"10.77.0.1:11811", "10.77.0.2:11812"};
  eprosima::fastdds::dds::DomainParticipantQos qos;
  gnc::bus::apply_security(s, qos);
  const auto& d = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(d.discoveryProtocol, eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(d.m_DiscoveryServers.size(), 2u);
  int id = 0;
  for (const auto& server : d.m_DiscoveryServers) {
    const unsigned char expected_prefix[12] = {0x44, 0x53, static_cast<unsigned char>(id), 0x5f, 0x45, 0x50,
                                               0x52, 0x4f, 0x53, 0x49, 0x4d, 0x41};
    for (int i = 0; i < 12; ++i) EXPECT_EQ(server.guidPrefix.value[i], expected_prefix[i]) << "server " << id;
    ASSERT_EQ(server.metatrafficUnicastLocatorList.size(), 1u);
    const auto& locator = *server.metatrafficUnicastLocatorList.begin();
    EXPECT_EQ(locator.port, id == 0 ? 11811u : 11812u);
    EXPECT_EQ(locator.address[12], 10);
    EXPECT_EQ(locator.address[15], id == 0 ? 1 : 2);
    ++id;
  }
  EXPECT_TRUE(qos.wire_protocol().builtin.initialPeersList.empty());
}

TEST(DiscoveryServers, TheEnvironmentNamesThemWhenNoOptionDoes) {
  ::setenv("GNC_DISCOVERY_SERVERS", "10.0.0.1:11811;;10.0.0.2:11811", 1);
  EXPECT_EQ(gnc::bus::effective_discovery_servers({}), (std::vector<std::string>{"10.0.0.1:11811", "10.0.0.2:11811"}));
  EXPECT_EQ(gnc::bus::effective_discovery_servers({"10.0.0.9:1"}), std::vector<std::string>{"10.0.0.9:1"});
  ::unsetenv("GNC_DISCOVERY_SERVERS");
  EXPECT_TRUE(gnc::bus::effective_discovery_servers({}).empty());
}

// Fast DDS 2.9.1 cannot authenticate through a discovery server: a secured participant refuses one, saying so,
// before any PKI file is even looked at (so the refusal is the same with or without a PKI).
TEST(DiscoveryServers, ASecuredParticipantRefusesThemWithTheReason) {
  BusSecurity s;
  s.identity = "gnc-ephemeris";
  s.pki_dir = "/nonexistent";
  s.discovery_servers = {"10.77.0.1:11811"};
  eprosima::fastdds::dds::DomainParticipantQos qos;
  try {
    gnc::bus::apply_security(s, qos);
    ADD_FAILURE() << "a secured participant accepted a discovery server";
  } catch (const SecurityConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--insecure"), std::string::npos) << e.what();
  }
}

}  // namespace discovery

namespace peers {

using gnc::bus::BusSecurity;

std::vector<std::string> addresses(const eprosima::fastrtps::rtps::LocatorList_t& list) {
  std::vector<std::string> out;
  for (const auto& l : list)
    out.push_back(std::to_string(l.address[12]) + "." + std::to_string(l.address[13]) + "." +
                  std::to_string(l.address[14]) + "." + std::to_string(l.address[15]) + ":" + std::to_string(l.port));
  return out;
}

// Across hosts without a discovery server: discovery listens on the one interface, unicast, and announces to every
// participant id's port on this host and on each peer host (port 0 = each id in range), never multicast.
TEST(Peers, DiscoveryIsUnicastToThisInterfaceAndEveryPeer) {
  BusSecurity s;
  s.insecure = true;
  s.udp_interface = "10.77.0.1";
  s.peers = {"10.77.0.2", "10.77.0.3"};
  eprosima::fastdds::dds::DomainParticipantQos qos;
  gnc::bus::apply_security(s, qos);
  const auto& b = qos.wire_protocol().builtin;
  EXPECT_TRUE(b.metatrafficMulticastLocatorList.empty());
  EXPECT_EQ(addresses(b.metatrafficUnicastLocatorList), std::vector<std::string>{"10.77.0.1:0"});
  EXPECT_EQ(addresses(b.initialPeersList), (std::vector<std::string>{"10.77.0.1:0", "10.77.0.2:0", "10.77.0.3:0"}));
  EXPECT_EQ(b.discovery_config.discoveryProtocol, eprosima::fastrtps::rtps::DiscoveryProtocol_t::SIMPLE);
}

TEST(Peers, TheEnvironmentNamesInterfaceAndPeersWhenNoOptionDoes) {
  ::setenv("GNC_UDP_INTERFACE", "10.77.0.2", 1);
  ::setenv("GNC_PEERS", "10.77.0.1", 1);
  BusSecurity s;
  s.insecure = true;
  eprosima::fastdds::dds::DomainParticipantQos qos;
  gnc::bus::apply_security(s, qos);
  ::unsetenv("GNC_UDP_INTERFACE");
  ::unsetenv("GNC_PEERS");
  EXPECT_EQ(addresses(qos.wire_protocol().builtin.initialPeersList),
            (std::vector<std::string>{"10.77.0.2:0", "10.77.0.1:0"}));
}

TEST(Peers, AnInterfaceWithoutPeersOrABadAddressIsRefusedWithTheReason) {
  const auto refused = [](BusSecurity s, const std::string& why) {
    s.insecure = true;
    eprosima::fastdds::dds::DomainParticipantQos qos;
    try {
      gnc::bus::apply_security(s, qos);
      ADD_FAILURE() << "accepted";
    } catch (const gnc::bus::SecurityConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  BusSecurity lonely;
  lonely.udp_interface = "10.77.0.1";
  refused(lonely, "--peer");
  BusSecurity bad_peer = lonely;
  bad_peer.peers = {"10.77.0"};
  refused(bad_peer, "peer '10.77.0': not an IPv4 address");
  BusSecurity bad_interface;
  bad_interface.udp_interface = "eth0";
  bad_interface.peers = {"10.77.0.2"};
  refused(bad_interface, "UDP interface 'eth0': not an IPv4 address");
}

}  // namespace peers
