// The flown trajectory of a recording: attitude and ephemeris of the same tick joined into trajectory rows, a
// maneuver being the ticks whose attitude state tracks its id, a gap counted, and a maneuver the recording does not
// hold refused with the ones it does.
#include "recording/flown_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "bus/cdr_codec.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "test_files.hpp"
#include "trajectory/csv.hpp"

namespace gnc::recording {
namespace {

using test::TempPath;

template <typename T, typename PubSub>
Message as_message(const std::string& topic, const T& sample, std::uint64_t seq, const std::string& participant) {
  Message m;
  m.topic = topic;
  m.type = PubSub().getName();
  m.writer_guid = topic + participant;
  m.writer_participant = participant;
  m.writer_sequence = seq;
  m.sim_time_s = sample.header().stamp().t_s();
  m.tick = sample.header().stamp().tick();
  m.data = bus::encode_bytes<T, PubSub>(sample);
  return m;
}

// Tick k at t = 0.1 k: the ISS on a circle, the body yawing about +Z by k degrees, sunlit for k < 8.
gnc::EphemerisState ephemeris(std::uint64_t k) {
  gnc::EphemerisState e;
  e.header().stamp().tick(k);
  e.header().stamp().t_s(0.1 * static_cast<double>(k));
  const double th = 1e-3 * static_cast<double>(k);
  e.r_I().x(6.8e6 * std::cos(th));
  e.r_I().y(6.8e6 * std::sin(th));
  e.v_I().x(-7.66e3 * std::sin(th));
  e.v_I().y(7.66e3 * std::cos(th));
  e.sun_I().x(1.0);
  e.sunlit(k < 8);
  return e;
}

gnc::AttitudeState attitude(std::uint64_t k, const std::string& command_id) {
  gnc::AttitudeState a;
  a.header().stamp().tick(k);
  a.header().stamp().t_s(0.1 * static_cast<double>(k));
  const double half = 0.5 * static_cast<double>(k) * M_PI / 180.0;
  a.q_B_I().w(std::cos(half));
  a.q_B_I().z(std::sin(half));
  a.w_B().z(M_PI / 180.0 / 0.1);
  a.tau_applied_B().x(static_cast<double>(k));
  a.command_id(command_id);
  return a;
}

Message ephemeris_message(const gnc::EphemerisState& e, std::uint64_t seq, const std::string& participant = "gnc-ephemeris") {
  return as_message<gnc::EphemerisState, gnc::EphemerisStatePubSubType>("ephemeris/state", e, seq, participant);
}
Message attitude_message(const gnc::AttitudeState& a, std::uint64_t seq, const std::string& participant = "gnc-actuator-sim") {
  return as_message<gnc::AttitudeState, gnc::AttitudeStatePubSubType>("attitude/state", a, seq, participant);
}

// Ticks 0..9: command "hold-a" for 0..4, "yaw-b" for 5..9; the ephemeris of tick 7 was never recorded; a forger's
// samples of ticks 5 and 8 arrive first.
void write_fixture(const std::string& path) {
  Writer w(path, OpenMode::kCreate);
  for (std::uint64_t k = 0; k < 10; ++k) {
    if (k == 5) {
      auto forged = attitude(k, "yaw-b");
      forged.tau_applied_B().x(-1e9);
      w.add(attitude_message(forged, 1, "test-forger"));
      w.add(attitude_message(attitude(k, "forged-c"), 2, "test-forger"));
    }
    if (k == 8) {
      auto forged = ephemeris(k);
      forged.header().stamp().t_s(std::nan(""));
      forged.sunlit(true);
      w.add(ephemeris_message(forged, 1, "test-forger"));
    }
    if (k != 7) w.add(ephemeris_message(ephemeris(k), k + 1));
    w.add(attitude_message(attitude(k, k < 5 ? "hold-a" : "yaw-b"), k + 1));
  }
  // A restarted actuator repeats tick 6 from its history: the first one counts.
  w.add(attitude_message(attitude(6, "yaw-b"), 1));
}

TEST(FlownTrajectory, AManeuverIsItsTicksJoinedWithTheirEphemerisFromTheirOwners) {
  TempPath file;
  write_fixture(file.str());
  Reader r(file.str());
  EXPECT_EQ(flown_command_ids(r), (std::vector<std::string>{"hold-a", "yaw-b"}));  // not the forger's "forged-c"
  const auto f = flown_trajectory(r, "yaw-b");
  EXPECT_EQ(f.first_tick, 5u);
  EXPECT_EQ(f.last_tick, 9u);
  EXPECT_EQ(f.missing_ticks, 1u);  // tick 7 has no ephemeris
  ASSERT_EQ(f.samples.size(), 4u);
  const std::vector<std::uint64_t> ticks{5, 6, 8, 9};
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const auto k = ticks[i];
    const auto& s = f.samples[i];
    const auto e = ephemeris(k);
    EXPECT_DOUBLE_EQ(s.t_s, 0.1 * static_cast<double>(k));
    EXPECT_NEAR(s.q_B_I.angularDistance(math::Quat(Eigen::AngleAxisd(static_cast<double>(k) * M_PI / 180.0, math::Vec3::UnitZ()))), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(s.tau_B.x(), static_cast<double>(k));
    EXPECT_DOUBLE_EQ(s.w_B.z(), M_PI / 180.0 / 0.1);
    EXPECT_DOUBLE_EQ(s.r_I.x(), e.r_I().x());
    EXPECT_DOUBLE_EQ(s.v_I.y(), e.v_I().y());
    EXPECT_EQ(s.sunlit, k < 8);
  }
  // The rows are a valid trajectory CSV (unit quaternion and sun, increasing time) for `gnc-analyze ssv`.
  std::stringstream csv;
  trajectory::write_csv(csv, f.samples);
  EXPECT_EQ(trajectory::read_csv(csv, "flown").size(), 4u);
  EXPECT_EQ(flown_trajectory(r, "").samples.size(), 9u);  // every tick with both samples
}

TEST(FlownTrajectory, AManeuverNotInTheRecordingNamesTheOnesThatAre) {
  TempPath file;
  write_fixture(file.str());
  Reader r(file.str());
  try {
    flown_trajectory(r, "opm-c");
    FAIL() << "exported a maneuver that was never flown";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("maneuver 'opm-c' has fewer than two recorded ticks"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("maneuvers flown: hold-a, yaw-b"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gnc::recording
