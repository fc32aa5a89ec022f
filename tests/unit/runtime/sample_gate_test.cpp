// The gate every reader applies: field checks, time against tick at the learned control rate, tick order, and the
// refusal counts the service reports on system/health.
#include "runtime/sample_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using gnc::runtime::SampleGate;

eprosima::fastdds::dds::SampleInfo from_writer(unsigned char id) {
  eprosima::fastdds::dds::SampleInfo info;
  for (int i = 0; i < 16; ++i) info.publication_handle.value[i] = static_cast<eprosima::fastrtps::rtps::octet>(i == 15 ? id : 7);
  return info;
}

gnc::AttitudeState state_at(std::uint64_t tick, double rate_hz) {
  gnc::AttitudeState s;
  s.header().source("gnc-actuator-sim");
  s.header().stamp().tick(tick);
  s.header().stamp().t_s(double(tick) / rate_hz);
  s.mode("TRACKING");
  s.q_B_I().w(1.0);
  s.q_B_L().w(1.0);
  return s;
}

gnc::EphemerisState clock_at(std::uint64_t tick, double rate_hz) {
  gnc::EphemerisState e;
  e.header().source("gnc-ephemeris");
  e.header().stamp().tick(tick);
  e.header().stamp().t_s(double(tick) / rate_hz);
  e.control_rate_hz(rate_hz);
  e.r_I().x(6.778e6);
  e.v_I().y(7669.0);
  e.q_L_I().w(1.0);
  e.sun_I().z(1.0);
  return e;
}

TEST(SampleGate, AnswersAreCheckedAgainstTheirTickOnceTheRateIsKnown) {
  gnc::runtime::RefusalCounts counts;
  gnc::runtime::ServiceLog log("test");
  auto rate = std::make_shared<std::atomic<double>>(0.0);
  SampleGate<gnc::EphemerisState> clock(counts, log, "ephemeris/state", rate);
  SampleGate<gnc::AttitudeState> answers(counts, log, "attitude/state", rate);

  auto off = state_at(100, 10.0);
  off.header().stamp().t_s(10.0 + 1e6);  // a time stamp 1e6 s away from its tick
  EXPECT_TRUE(answers.admit(off, from_writer(1))) << "the rate is not known yet: nothing to compare with";

  auto e = clock_at(101, 10.0);
  ASSERT_TRUE(clock.admit(e, from_writer(9)));
  EXPECT_DOUBLE_EQ(rate->load(), 10.0) << "learned from the first admitted clock sample";

  auto off2 = state_at(101, 10.0);
  off2.header().stamp().t_s(10.1 + 1e6);
  EXPECT_FALSE(answers.admit(off2, from_writer(2)));
  auto good = state_at(101, 10.0);
  good.header().stamp().t_s(good.header().stamp().t_s() * (1.0 + 1e-12));  // rounding of accumulated steps
  EXPECT_TRUE(answers.admit(good, from_writer(1)));
  auto back = state_at(50, 10.0);
  EXPECT_FALSE(answers.admit(back, from_writer(1)));

  const auto rows = counts.by_reason();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(counts.total(), 2u);
  for (const auto& r : rows) {
    EXPECT_EQ(r.topic, "attitude/state");
    EXPECT_TRUE(r.reason == "time does not match the tick" || r.reason == "tick went backwards") << r.reason;
  }
}

TEST(SampleGate, ARenormalisedQuaternionReachesTheModelUnit) {
  gnc::runtime::RefusalCounts counts;
  gnc::runtime::ServiceLog log("test");
  SampleGate<gnc::AttitudeState> gate(counts, log, "attitude/state", std::make_shared<std::atomic<double>>(10.0));
  auto s = state_at(5, 10.0);
  s.q_B_I().w(1.0 + 5e-7);
  ASSERT_TRUE(gate.admit(s, from_writer(1)));
  EXPECT_NEAR(s.q_B_I().w(), 1.0, 1e-15);
  EXPECT_EQ(counts.total(), 0u);
}

TEST(SampleGate, AStreamOwnerLostLetsItsReplacementResynchronise) {
  gnc::runtime::RefusalCounts counts;
  gnc::runtime::ServiceLog log("test");
  SampleGate<gnc::AttitudeState> gate(counts, log, "attitude/state", std::make_shared<std::atomic<double>>(10.0));
  auto first = state_at(100, 10.0);
  ASSERT_TRUE(gate.admit(first, from_writer(1)));
  auto far = state_at(900, 10.0), next = state_at(901, 10.0), after = state_at(902, 10.0);
  EXPECT_FALSE(gate.admit(far, from_writer(2)));
  EXPECT_FALSE(gate.admit(next, from_writer(2)));
  gate.on_liveliness(-1, gnc::bus::writer_key(from_writer(1).publication_handle));  // the owner's writer is lost
  EXPECT_FALSE(gate.admit(next, from_writer(2)));
  EXPECT_TRUE(gate.admit(after, from_writer(2)));
}

}  // namespace
