#include <memory>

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
