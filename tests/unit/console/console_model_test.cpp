// The console's view model, driven sample by sample: progress and propellant against closed forms, the predicted
// curve against a rotation whose body sun rate is known exactly, the lockstep rate, command lifecycles, liveliness.
#include "console/console_model.hpp"
#include "ground_format/format.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gnc::console {
namespace {

using nlohmann::json;

gnc::Header header(const std::string& source, double t_s, std::uint64_t tick = 0) {
  gnc::Header h;
  h.source(source);
  gnc::SimTime stamp;
  stamp.t_s(t_s);
  stamp.tick(tick);
  h.stamp(stamp);
  return h;
}

gnc::EphemerisState ephemeris(double t_s, std::uint64_t tick) {
  gnc::EphemerisState e;
  e.header(header("gnc-ephemeris", t_s, tick));
  gnc::Vector3 sun;
  sun.x(1.0);
  e.sun_I(sun);
  e.sunlit(true);
  return e;
}

gnc::AttitudeState attitude(double t_s, double propellant_kg) {
  gnc::AttitudeState a;
  a.header(header("gnc-actuator-sim", t_s));
  a.propellant_kg(propellant_kg);
  a.mode("TRACKING");
  gnc::Quaternion q;
  q.w(1.0);
  a.q_B_L(q);
  a.q_B_I(q);
  return a;
}

// A plan that turns the body about +Z at `rate_deg_per_min` with the sun along inertial +X: the sun then turns in the
// body at exactly that rate (the axis is perpendicular to the sun), so every predicted rate and window average is it.
gnc::ManeuverPlan turning_plan(double start_t_s, double duration_s, double rate_deg_per_min, double dt_s = 10.0) {
  gnc::ManeuverPlan p;
  p.header(header("gnc-attitude-planner", 0.0));
  p.plan_id("m-1");
  p.algorithm("eigenaxis");
  p.start_t_s(start_t_s);
  p.duration_s(duration_s);
  p.predicted_propellant_kg(2.0);
  p.min_sunlit_avg_rate_deg_per_min(rate_deg_per_min);
  for (double t = start_t_s; t <= start_t_s + duration_s + 1e-9; t += dt_s) {
    const double half = 0.5 * (rate_deg_per_min / 60.0) * (t - start_t_s) * M_PI / 180.0;
    gnc::PlanSample s;
    s.t_s(t);
    gnc::Quaternion q;
    q.w(std::cos(half));
    q.z(std::sin(half));
    s.q_B_I(q);
    s.sunlit(true);
    p.samples().push_back(s);
  }
  return p;
}

gnc::CommandAck ack(const std::string& id, const std::string& service, gnc::AckState state, double t_s) {
  gnc::CommandAck a;
  a.command_id(id);
  a.header(header(service, t_s));
  a.state(state);
  return a;
}

TEST(ConsoleModel, ProgressAndPropellantOfTheManeuverInFlight) {
  ConsoleModel m({});
  m.on_ephemeris(ephemeris(50.0, 500), 0.0);
  m.on_attitude(attitude(50.0, 1.0));
  m.on_plan(turning_plan(100.0, 200.0, 1.0));
  m.on_attitude(attitude(100.0, 1.25));  // the propellant on board at the start
  m.on_ephemeris(ephemeris(150.0, 1500), 1.0);
  m.on_attitude(attitude(150.0, 1.75));
  m.on_ack(ack("m-1", "gnc-attitude-planner", gnc::ACK_EXECUTING, 100.0));
  const json man = m.state(1.0)["maneuver"];
  EXPECT_DOUBLE_EQ(man["percent"].get<double>(), 25.0);  // (150 - 100) / 200
  EXPECT_DOUBLE_EQ(man["elapsed_s"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(man["remaining_s"].get<double>(), 150.0);
  EXPECT_DOUBLE_EQ(man["propellant_used_kg"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(man["propellant_predicted_kg"].get<double>(), 2.0);
  EXPECT_EQ(man["phase"], "EXECUTING");
  m.on_ephemeris(ephemeris(400.0, 4000), 2.0);
  m.on_ack(ack("m-1", "gnc-attitude-planner", gnc::ACK_COMPLETED, 300.0));
  EXPECT_DOUBLE_EQ(m.state(2.0)["maneuver"]["percent"].get<double>(), 100.0);  // clamped past the end
  EXPECT_EQ(m.state(2.0)["maneuver"]["phase"], "COMPLETED");
}

// The rule the console shares with gnc-ground's progress lines: clamped to the maneuver, nothing for no duration.
TEST(ManeuverProgress, ClampedToTheManeuverAndEmptyWithoutADuration) {
  const auto before = gnc::ground::maneuver_progress(50.0, 100.0, 200.0);
  EXPECT_EQ(before.elapsed_s, 0.0);
  EXPECT_EQ(before.remaining_s, 200.0);
  EXPECT_EQ(before.percent, 0.0);
  const auto mid = gnc::ground::maneuver_progress(250.0, 100.0, 200.0);
  EXPECT_DOUBLE_EQ(mid.percent, 75.0);
  EXPECT_DOUBLE_EQ(mid.elapsed_s + mid.remaining_s, 200.0);
  for (const double bad : {0.0, -5.0, std::nan("")}) {
    const auto none = gnc::ground::maneuver_progress(250.0, 100.0, bad);
    EXPECT_EQ(none.percent, 0.0) << bad;
    EXPECT_EQ(none.remaining_s, 0.0) << bad;
  }
}

TEST(ConsoleModel, PropellantUseIsUnknownToAConsoleThatJoinedAfterTheStart) {
  ConsoleModel m({});
  m.on_plan(turning_plan(100.0, 200.0, 1.0));
  m.on_ephemeris(ephemeris(150.0, 1500), 0.0);
  m.on_attitude(attitude(150.0, 1.75));
  EXPECT_TRUE(m.state(0.0)["maneuver"]["propellant_used_kg"].is_null());
  EXPECT_DOUBLE_EQ(m.state(0.0)["maneuver"]["percent"].get<double>(), 25.0);
}

TEST(ConsoleModel, TheSamePlanAgainKeepsThePropellantAtItsStart) {
  ConsoleModel m({});
  m.on_plan(turning_plan(100.0, 200.0, 1.0));
  m.on_attitude(attitude(99.9, 1.25));
  m.on_ephemeris(ephemeris(150.0, 1500), 0.0);
  m.on_attitude(attitude(150.0, 1.75));
  m.on_plan(turning_plan(100.0, 200.0, 1.0));  // resent by its durable history
  EXPECT_DOUBLE_EQ(m.state(0.0)["maneuver"]["propellant_used_kg"].get<double>(), 0.5);
  m.on_plan(turning_plan(400.0, 200.0, 1.0));  // another plan (same id, another start): counted from its own start
  m.on_attitude(attitude(399.9, 2.0));
  m.on_ephemeris(ephemeris(450.0, 4500), 0.0);
  m.on_attitude(attitude(450.0, 2.25));
  EXPECT_DOUBLE_EQ(m.state(0.0)["maneuver"]["propellant_used_kg"].get<double>(), 0.25);
}

TEST(ConsoleModel, ThePredictedCurveOfAKnownRotation) {
  ConsoleModel m({});
  m.on_plan(turning_plan(0.0, 3600.0, 2.5));
  const auto before_sun = m.predicted_version();
  EXPECT_TRUE(m.predicted()["points"].empty());  // no sun yet: no curve
  m.on_ephemeris(ephemeris(0.0, 0), 0.0);
  EXPECT_GT(m.predicted_version(), before_sun);
  const json p = m.predicted();
  ASSERT_GT(p["points"].size(), 300u);
  std::size_t with_window = 0;
  for (const auto& point : p["points"]) {
    EXPECT_NEAR(point[1].get<double>(), 2.5, 1e-9);
    if (!point[2].is_null()) {
      ++with_window;
      EXPECT_NEAR(point[2].get<double>(), 2.5, 1e-9);
      EXPECT_GE(point[0].get<double>(), 20.0 * 60.0 - 1e-6);  // a 20-min window ends 20 min after the first sample at the earliest
    }
  }
  EXPECT_GT(with_window, 100u);
}

TEST(ConsoleModel, LockstepRateOverAWallSecond) {
  ConsoleModel m({});
  for (int k = 0; k <= 1500; ++k) m.on_ephemeris(ephemeris(0.1 * k, static_cast<std::uint64_t>(k)), k / 1000.0);
  EXPECT_NEAR(m.state(1.5)["sim"]["ticks_per_s"].get<double>(), 1000.0, 1e-6);
  EXPECT_EQ(m.state(1.5)["sim"]["mode"], "lockstep");
}

TEST(ConsoleModel, ACommandAndItsLifecycle) {
  ConsoleModel m({});
  m.on_ephemeris(ephemeris(42.0, 420), 0.0);
  gnc::GroundCommand c;
  c.header(header("gnc-console", 0.0));
  c.command_id("c-1");
  c.kind(gnc::GROUND_HOLD);
  m.on_command(c, "ground-operator", "2026-12-24T10:00:00Z");
  m.on_command(c, "ground-operator", "2026-12-24T10:00:01Z");  // the same id again: one entry
  m.on_ack(ack("c-1", "gnc-attitude-planner", gnc::ACK_RECEIVED, 42.0));
  m.on_ack(ack("c-1", "gnc-attitude-planner", gnc::ACK_ACCEPTED, 42.0));
  m.on_ack(ack("c-1", "gnc-attitude-planner", gnc::ACK_ACCEPTED, 42.0));  // resent by a transient-local history
  m.on_ack(ack("c-1", "gnc-attitude-planner", gnc::ACK_COMPLETED, 42.1));
  const json commands = m.state(0.0)["commands"];
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0]["sender"], "gnc-console (ground-operator)");
  EXPECT_EQ(commands[0]["kind"], "HOLD");
  EXPECT_EQ(commands[0]["state"], "COMPLETED");
  EXPECT_EQ(commands[0]["acks"].size(), 3u);
  EXPECT_DOUBLE_EQ(commands[0]["sent_t_s"].get<double>(), 42.0);
  EXPECT_EQ(commands[0]["sent_wall"], "2026-12-24T10:00:00Z");
}

TEST(ConsoleModel, LivelinessFollowsTheWriter) {
  ConsoleModel m({});
  gnc::ServiceHealth h;
  h.service("gnc-thermal-monitor");
  h.state("RUNNING");
  h.pid(100);
  m.on_health(h, "writer-a", 0.0);
  m.on_health_writer_lost("writer-b");  // another writer: no change
  EXPECT_TRUE(m.state(0.0)["services"][0]["alive"].get<bool>());
  m.on_health_writer_lost("writer-a");
  EXPECT_FALSE(m.state(0.5)["services"][0]["alive"].get<bool>());
  h.pid(101);  // restarted: a new writer
  m.on_health(h, "writer-c", 2.0);
  const json s = m.state(2.5)["services"][0];
  EXPECT_TRUE(s["alive"].get<bool>());
  EXPECT_EQ(s["pid"], 101);
  EXPECT_DOUBLE_EQ(s["age_s"].get<double>(), 0.5);
}

TEST(ConsoleModel, NonFiniteValuesBecomeNullAndForgedTextStaysPrintable) {
  ConsoleModel m({});
  gnc::SsvAlarm a;
  a.alarm_id(std::string("rate-\x1b[31m-\xff"));
  a.header(header("gnc-thermal-monitor", 10.0));
  a.value(NAN);
  a.raised_t_s(10.0);
  a.cleared_t_s(-1.0);
  a.acknowledged_t_s(-1.0);
  m.on_alarm(a);
  const json alarm = m.state(0.0)["alarms"][0];
  EXPECT_TRUE(alarm["value"].is_null());
  EXPECT_TRUE(alarm["cleared_t_s"].is_null());
  const std::string id = alarm["alarm_id"];
  EXPECT_EQ(id.find('\x1b'), std::string::npos);
  EXPECT_NO_THROW((void)m.state(0.0).dump());  // valid UTF-8 throughout
}

}  // namespace
}  // namespace gnc::console
