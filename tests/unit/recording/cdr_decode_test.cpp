// A recorded sample decodes with Fast CDR alone into the sample the bus carried: the bytes gnc-record stores are the
// type support's own encoding (encapsulation + CDR), so every field comes back exactly, and a cut-off payload is an
// error, not garbage.
#include "recording/cdr_decode.hpp"

#include <gtest/gtest.h>

#include "bus/cdr_codec.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_groundPubSubTypes.h"

namespace gnc::recording {
namespace {

gnc::AttitudeState attitude_sample() {
  gnc::AttitudeState a;
  a.header().source("gnc-actuator-sim");
  a.header().seq(123456789012ULL);
  a.header().stamp().t_s(5580.1);
  a.header().stamp().tick(55801);
  a.q_B_I().w(0.5);
  a.q_B_I().x(-0.5);
  a.q_B_I().y(0.5);
  a.q_B_I().z(-0.5);
  a.w_B().y(-1.1e-3);
  a.tau_applied_B().z(12.5);
  a.propellant_kg(3.25);
  a.mode("TRACKING");
  a.command_id("fs-1");
  a.attitude_error_deg(0.125);
  return a;
}

TEST(CdrDecode, TheBusEncodingComesBackFieldForField) {
  const auto a = attitude_sample();
  const auto bytes = bus::encode_bytes<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(a);
  const auto back = decode_cdr<gnc::AttitudeState>(bytes);
  EXPECT_EQ(back, a);  // the generated operator== compares every member
  EXPECT_EQ(back.command_id().to_string(), "fs-1");
  EXPECT_EQ(back.header().stamp().tick(), 55801u);
  EXPECT_EQ(back.q_B_I().z(), -0.5);
}

TEST(CdrDecode, StringsOfAnyBytesSurvive) {
  gnc::GroundCommand c;
  c.command_id(std::string("bad\xff\x01id"));
  c.to_attitude(std::string(64, 'x'));
  const auto bytes = bus::encode_bytes<gnc::GroundCommand, gnc::GroundCommandPubSubType>(c);
  EXPECT_EQ(decode_cdr<gnc::GroundCommand>(bytes), c);
}

TEST(CdrDecode, ATruncatedPayloadIsAnError) {
  auto bytes = bus::encode_bytes<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(attitude_sample());
  bytes.resize(bytes.size() / 2);
  EXPECT_THROW(decode_cdr<gnc::AttitudeState>(bytes), std::invalid_argument);
  EXPECT_THROW(decode_cdr<gnc::AttitudeState>({}), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::recording
