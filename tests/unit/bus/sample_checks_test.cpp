// Sample checks of the flight streams: valid samples (ISS-like values written here, not taken from the code) pass,
// and each kind of corruption a buggy or hostile writer can produce is refused with its reason.
#include "bus/sample_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using gnc::bus::check;
using gnc::bus::TickOrder;
using gnc::bus::valid_utf8;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

gnc::Quaternion quat(double w, double x, double y, double z) {
  gnc::Quaternion q;
  q.w(w), q.x(x), q.y(y), q.z(z);
  return q;
}

gnc::Vector3 vec(double x, double y, double z) {
  gnc::Vector3 v;
  v.x(x), v.y(y), v.z(z);
  return v;
}

gnc::Header header(double t_s, std::uint64_t tick) {
  gnc::Header h;
  h.source("gnc-ephemeris");
  h.seq(1);
  h.stamp().t_s(t_s);
  h.stamp().tick(tick);
  return h;
}

gnc::EphemerisState ephemeris() {
  gnc::EphemerisState e;
  e.header(header(123.4, 1234));  // 10 Hz: t = k / 10
  e.time_scale(0.0);
  e.control_rate_hz(10.0);
  e.r_I(vec(6.778e6, 0.0, 0.0));    // 400 km altitude
  e.v_I(vec(0.0, 7669.0, 0.0));
  e.q_L_I(quat(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0));
  e.w_LI_I(vec(0.0, 0.0, 1.13e-3)); // 2 pi / 92.6 min
  e.sun_I(vec(0.0, 0.6, 0.8));
  e.beta_deg(23.0);
  e.orbit_angle_from_noon_deg(-40.0);
  e.orbit_noon_t_s(0.0);
  e.next_orbit_noon_t_s(5556.0);
  e.has_eclipse(true);
  e.eclipse_entry_t_s(1800.0);
  e.eclipse_exit_t_s(3900.0);
  return e;
}

gnc::AttitudeCommand command() {
  gnc::AttitudeCommand c;
  c.header(header(123.4, 1234));
  c.command_id("maneuver-1");
  c.mode(gnc::COMMAND_MANEUVER);
  c.streaming(true);
  c.q_B_I(quat(1.0, 0.0, 0.0, 0.0));
  c.q_B_L(quat(std::cos(0.1), 0.0, 0.0, std::sin(0.1)));
  c.w_B(vec(0.0, -1.13e-3, 2e-4));
  c.w_dot_B(vec(0.0, 0.0, 1e-7));
  c.tau_ff_B(vec(12.0, -300.0, 45.0));
  return c;
}

gnc::AttitudeState attitude() {
  gnc::AttitudeState s;
  s.header(header(123.4, 1234));
  s.q_B_I(quat(1.0, 0.0, 0.0, 0.0));
  s.q_B_L(quat(1.0, 0.0, 0.0, 0.0));
  s.yaw_deg(-179.9);
  s.w_B(vec(0.0, -1.13e-3, 0.0));
  s.propellant_kg(7.2);
  s.mode("TRACKING");
  s.command_id("maneuver-1");
  s.attitude_error_deg(0.02);
  return s;
}

TEST(SampleChecks, ValidSamplesPass) {
  auto e = ephemeris();
  auto c = command();
  auto a = attitude();
  gnc::ThermalStatus t;
  t.header(header(123.4, 1234));
  t.min_window_avg_rate_deg_per_min(-1.0);  // "none yet"
  EXPECT_EQ(check(e), std::nullopt);
  EXPECT_EQ(check(c), std::nullopt);
  EXPECT_EQ(check(a), std::nullopt);
  EXPECT_EQ(check(t), std::nullopt);
}

TEST(SampleChecks, QuaternionWithinToleranceIsRenormalisedBeyondIsRefused) {
  auto c = command();
  c.q_B_I(quat(1.0 + 5e-7, 0.0, 0.0, 0.0));
  ASSERT_EQ(check(c), std::nullopt);
  EXPECT_NEAR(c.q_B_I().w(), 1.0, 1e-15);
  c.q_B_I(quat(1.0 + 2e-6, 0.0, 0.0, 0.0));
  EXPECT_EQ(check(c), "quaternion not unit");
  c = command();
  c.q_B_L(quat(kNaN, 0.0, 0.0, 0.0));
  EXPECT_EQ(check(c), "quaternion not unit");
}

TEST(SampleChecks, ForgedClockTicksAreRefused) {
  auto e = ephemeris();
  e.header().stamp().t_s(kNaN);  // the sample that crashed the actuator and the planner
  e.header().stamp().tick(std::uint64_t{1} << 62);
  EXPECT_EQ(check(e), "time not finite");
  e = ephemeris();
  e.header().stamp().tick(std::uint64_t{1} << 62);
  EXPECT_EQ(check(e), "tick out of range");
  e = ephemeris();
  e.header().stamp().t_s(124.4);  // one second off its tick
  EXPECT_EQ(check(e), "time does not match the tick");
  e = ephemeris();
  e.header().stamp().t_s(-0.1);
  EXPECT_EQ(check(e), "time negative");
  e = ephemeris();
  e.control_rate_hz(0.0);
  EXPECT_EQ(check(e), "control rate out of range");
  e = ephemeris();
  e.time_scale(0.001);
  EXPECT_EQ(check(e), "time scale out of range");
}

TEST(SampleChecks, ImplausibleOrbitAndSunAreRefused) {
  auto e = ephemeris();
  e.r_I(vec(0.0, 0.0, 0.0));  // LVLH undefined at the Earth's centre
  EXPECT_EQ(check(e), "position out of range");
  e = ephemeris();
  e.v_I(vec(kInf, 0.0, 0.0));
  EXPECT_EQ(check(e), "velocity out of range");
  e = ephemeris();
  e.sun_I(vec(0.0, 1.2, 1.6));
  EXPECT_EQ(check(e), "sun vector not unit");
  e = ephemeris();
  e.beta_deg(91.0);
  EXPECT_EQ(check(e), "beta out of range");
  e = ephemeris();
  e.eclipse_exit_t_s(kNaN);
  EXPECT_EQ(check(e), "event time not finite");
}

TEST(SampleChecks, CommandsAndStatesWithBadFieldsAreRefused) {
  auto c = command();
  c.mode(static_cast<gnc::CommandMode>(7));
  EXPECT_EQ(check(c), "mode out of range");
  c = command();
  c.tau_ff_B(vec(0.0, kInf, 0.0));
  EXPECT_EQ(check(c), "torque out of range");
  c = command();
  c.w_B(vec(2.0, 0.0, 0.0));  // 115 deg/s
  EXPECT_EQ(check(c), "rate out of range");
  c = command();
  c.command_id(std::string("id-\xff"));
  EXPECT_EQ(check(c), "command id not UTF-8");
  auto a = attitude();
  a.mode("ROGUE");
  EXPECT_EQ(check(a), "mode out of range");
  a = attitude();
  a.propellant_kg(-1.0);
  EXPECT_EQ(check(a), "propellant out of range");
  a = attitude();
  a.pitch_deg(kNaN);
  EXPECT_EQ(check(a), "angle out of range");
  gnc::ThermalStatus t;
  t.header(header(1.0, 10));
  t.axis_dwell_min()[3] = kNaN;
  EXPECT_EQ(check(t), "dwell out of range");
}

TEST(SampleChecks, Utf8FollowsRfc3629) {
  EXPECT_TRUE(valid_utf8(""));
  EXPECT_TRUE(valid_utf8("hold +XVV"));
  EXPECT_TRUE(valid_utf8("\xce\xb2 = 75\xc2\xb0"));      // beta = 75 degrees
  EXPECT_TRUE(valid_utf8("\xe2\x82\xac"));              // euro sign, 3 bytes
  EXPECT_TRUE(valid_utf8("\xf0\x9f\x9b\xb0"));          // satellite, 4 bytes
  EXPECT_FALSE(valid_utf8("\x80"));                     // a continuation byte first
  EXPECT_FALSE(valid_utf8("ok\xce"));                   // truncated
  EXPECT_FALSE(valid_utf8("\xc0\xaf"));                 // overlong '/'
  EXPECT_FALSE(valid_utf8("\xed\xa0\x80"));             // UTF-16 surrogate
  EXPECT_FALSE(valid_utf8("\xf4\x90\x80\x80"));         // beyond U+10FFFF
  EXPECT_FALSE(valid_utf8("\xff"));
}

TEST(TickOrder, RepeatsAndSmallStepsPassBackwardsAndJumpsDoNot) {
  TickOrder order(10);
  EXPECT_EQ(order.admit(1, 500), std::nullopt);  // joins the stream anywhere
  EXPECT_EQ(order.admit(1, 501), std::nullopt);
  EXPECT_EQ(order.admit(1, 501), std::nullopt);  // answered again
  EXPECT_EQ(order.admit(1, 511), std::nullopt);  // 10 periods: the limit
  EXPECT_EQ(order.admit(1, 510), "tick went backwards");
  EXPECT_EQ(order.admit(1, 522), "tick jumped ahead");
  EXPECT_EQ(order.newest(), 511u);
}

TEST(TickOrder, ForgedJumpNeverMovesTheStreamAConfirmedOneDoes) {
  TickOrder order(10);
  ASSERT_EQ(order.admit(1, 100), std::nullopt);
  EXPECT_EQ(order.admit(2, std::uint64_t{1} << 40), "tick jumped ahead");  // a forger
  EXPECT_EQ(order.admit(1, 101), std::nullopt);                          // the clock goes on
  EXPECT_EQ(order.admit(2, 5000), "tick jumped ahead");
  EXPECT_EQ(order.admit(3, 5001), "tick jumped ahead") << "a successor from another writer confirms nothing";
  EXPECT_EQ(order.newest(), 101u);
  // The clock really moved on (samples lost to a full history): its next tick confirms the jump.
  EXPECT_EQ(order.admit(1, 900), "tick jumped ahead");
  EXPECT_EQ(order.admit(1, 901), std::nullopt);
  EXPECT_EQ(order.newest(), 901u);
}

TEST(TickOrder, AWriterThatDoesNotOwnTheStreamCannotDragItAwayByRepeatingAJump) {
  TickOrder order(10);
  ASSERT_EQ(order.admit(1, 100), std::nullopt);
  EXPECT_EQ(order.admit(2, 1100), "tick jumped ahead");
  EXPECT_EQ(order.admit(2, 1101), "tick jumped ahead") << "writer 2 does not own the stream";
  EXPECT_EQ(order.admit(2, 1102), "tick jumped ahead");
  EXPECT_EQ(order.admit(1, 101), std::nullopt);
  EXPECT_EQ(order.newest(), 101u);
}

TEST(TickOrder, AReplacementResynchronisesOnceTheOwnerIsLost) {
  // A restarted thermal monitor: its predecessor answered 100, the clock ran on without it (an optional peer).
  TickOrder order(10);
  ASSERT_EQ(order.admit(1, 100), std::nullopt);
  EXPECT_EQ(order.admit(2, 1100), "tick jumped ahead");
  EXPECT_EQ(order.admit(2, 1101), "tick jumped ahead") << "the predecessor is still alive as far as we know";
  order.release(3);  // some other writer lost: changes nothing
  EXPECT_EQ(order.admit(2, 1102), "tick jumped ahead");
  order.release(1);  // the predecessor's liveliness lost
  EXPECT_EQ(order.admit(2, 1103), "tick jumped ahead");
  EXPECT_EQ(order.admit(2, 1104), std::nullopt) << "confirmed by its successor, the owner being gone";
  EXPECT_EQ(order.admit(1, 105), "tick went backwards");
  EXPECT_EQ(order.newest(), 1104u);
}

TEST(TickOrder, ARestartedWriterRepeatingTheNewestTickTakesTheStreamOver) {
  TickOrder order(10);
  ASSERT_EQ(order.admit(1, 100), std::nullopt);
  order.release(1);
  EXPECT_EQ(order.admit(2, 100), std::nullopt);  // a restarted clock publishes its last tick again
  EXPECT_EQ(order.admit(2, 5000), "tick jumped ahead");
  EXPECT_EQ(order.admit(2, 5001), std::nullopt) << "writer 2 owns the stream now";
}

TEST(GroundCommandChecks, EveryMalformedFieldHasItsReason) {
  gnc::GroundCommand c;
  c.command_id("man-1");
  c.kind(gnc::GROUND_MANEUVER);
  c.to_attitude("-XVV");
  c.algorithm("eigenaxis");
  c.start("now");
  c.duration_min(10.0);
  EXPECT_EQ(gnc::bus::check_command(c), std::nullopt);
  auto bad = c;
  bad.command_id("");
  EXPECT_EQ(gnc::bus::check_command(bad), "command id is empty");
  bad = c;
  bad.command_id("id-\xC0\xAF");  // an overlong '/'
  EXPECT_EQ(gnc::bus::check_command(bad), "command id is not UTF-8");
  bad = c;
  bad.kind(static_cast<gnc::GroundCommandKind>(77));
  EXPECT_EQ(gnc::bus::check_command(bad), "unknown command kind");
  bad = c;
  bad.to_attitude("ypr:\xFF,0,0");
  EXPECT_EQ(gnc::bus::check_command(bad), "a text field is not UTF-8");
  bad = c;
  bad.time_scale(kNaN);
  EXPECT_EQ(gnc::bus::check_command(bad), "time scale is not a finite number");
  bad = c;
  bad.duration_min(-kInf);
  EXPECT_EQ(gnc::bus::check_command(bad), "duration is not a finite number");
}

TEST(PlanChecks, PlanSamplesMustBeUnitAndInTimeOrder) {
  gnc::ManeuverPlan p;
  p.header(header(100.0, 1000));
  p.plan_id("man-1");
  p.algorithm("opm");
  p.start_t_s(120.0);
  p.duration_s(600.0);
  std::vector<gnc::PlanSample> rows(3);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].t_s(120.0 + 300.0 * double(i));
    rows[i].q_B_I(quat(1.0, 0.0, 0.0, 0.0));
  }
  p.samples(rows);
  EXPECT_EQ(check(p), std::nullopt);
  auto bad = p;
  bad.samples()[2].t_s(120.0);
  EXPECT_EQ(check(bad), "plan samples not in time order");
  bad = p;
  bad.samples()[1].q_B_I(quat(0.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(check(bad), "quaternion not unit");
  bad = p;
  bad.duration_s(kNaN);
  EXPECT_EQ(check(bad), "duration out of range");
  bad = p;
  bad.plan_id("");
  EXPECT_EQ(check(bad), "plan id empty");
}

TEST(Printable, AnyBytesBecomeEscapedUtf8AndTextStaysAsItIs) {
  using gnc::bus::printable;
  EXPECT_EQ(printable("man-42 \xC3\xA9t\xC3\xA9"), "man-42 \xC3\xA9t\xC3\xA9");  // UTF-8 text unchanged
  EXPECT_EQ(printable(std::string("a\xFF" "b")), "a\\xFFb");
  EXPECT_EQ(printable("\x1B[2J"), "\\x1B[2J") << "a terminal control sequence is shown, not obeyed";
  EXPECT_EQ(printable(std::string("\xE2\x82")), "\\xE2\\x82") << "a truncated sequence is two bytes escaped";
  EXPECT_TRUE(valid_utf8(printable(std::string("\xC0\xAF\xED\xA0\x80\xF4\x90\x80\x80"))));
}

}  // namespace
