// The ground/ack writer holds the acks of commands in progress and of the newest ended ones, never more: the
// instance count it reports on system/health is what the bound in profiles.xml has to cover.
#include "runtime/ack.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gnc::runtime {
namespace {

constexpr int kPrivateDomain = 150;  // this test's own DDS domain (no other test uses it)

TEST(AckPublisher, KeepsInProgressAndNewestEndedInstancesOnly) {
  bus::BusSecurity insecure;
  insecure.insecure = true;  // in-process, one participant: what is tested is the instance bookkeeping
  bus::Bus bus({kPrivateDomain, "", "ack-instances-test", insecure});
  AckPublisher acks(bus, "ack-instances-test");
  const std::size_t retention = AckPublisher::kFinishedRetention;
  const std::size_t ended = retention + 72;
  for (std::size_t i = 0; i < ended; ++i) {
    std::string id = "c";
    id += std::to_string(i);
    acks.publish(id, gnc::ACK_ACCEPTED, 0.0);
    acks.publish(id, gnc::ACK_COMPLETED, 1.0);
  }
  EXPECT_EQ(acks.instances(), retention);
  for (int i = 0; i < 5; ++i) {
    std::string id = "open";
    id += std::to_string(i);
    acks.publish(id, gnc::ACK_EXECUTING, 2.0);
  }
  EXPECT_EQ(acks.instances(), retention + 5);  // commands in progress are never unregistered
  std::string last = "c";
  last += std::to_string(ended - 1);
  acks.publish(last, gnc::ACK_COMPLETED, 3.0);  // a repeated terminal ack
  EXPECT_EQ(acks.instances(), retention + 5);
  acks.publish("open0", gnc::ACK_ABORTED, 4.0);  // ends: the oldest retained one is unregistered
  EXPECT_EQ(acks.instances(), retention + 4);
}

}  // namespace
}  // namespace gnc::runtime
