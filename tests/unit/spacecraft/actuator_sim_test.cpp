// The actuator simulator's core (docs/design.md §3, §9): tracking with PWM thrusters, safe hold on command loss,
// command validation.
#include <gtest/gtest.h>

#include <cmath>

#include "frames/euler.hpp"
#include "hold_reference.hpp"
#include "spacecraft/actuator_sim.hpp"
#include "test_models.hpp"

using namespace gnc;
using namespace gnc::spacecraft;

namespace {

constexpr double kDt = 0.1;

struct Fixture {
  SpacecraftModel model = test::iss_model();
  ephem::EphemerisModel eph = test::beta0_ephemeris();
  OrbitSampler orbit_at = orbit_sampler(eph);
  ActuatorSimCore sim{model};

  ActuatorTick step(std::optional<AttitudeCommand> c = std::nullopt) {
    return sim.step(eph.at(sim.state().t_s), orbit_at, c, kDt);
  }
  double t() const { return sim.state().t_s; }
};

bool same_state(const ActuatorSimState& a, const ActuatorSimState& b) {
  const bool same_cmd = a.active_command.has_value() == b.active_command.has_value() &&
                        (!a.active_command || a.active_command->t_s == b.active_command->t_s);
  return a.t_s == b.t_s && a.q_B_I.coeffs() == b.q_B_I.coeffs() && a.w_B == b.w_B &&
         a.propellant_used_kg == b.propellant_used_kg && a.mode == b.mode && same_cmd;
}

}  // namespace

TEST(ActuatorSim, StartsInSafeHoldAndTracksOnceCommanded) {
  Fixture f;
  const AttitudeState s0 = lvlh_hold_state(f.eph.at(0.0), Quat::Identity());
  f.sim.reset(0.0, s0.q_B_I, s0.w_B);
  EXPECT_EQ(f.sim.state().mode, ActuatorMode::kSafeHold);
  EXPECT_EQ(f.sim.state().safe_hold_reason, "no command yet");
  const ActuatorTick t0 = f.sim.report(f.eph.at(0.0));
  EXPECT_EQ(t0.t_s, 0.0);
  EXPECT_LT(math::attitude_error_rad(t0.q_B_L, Quat::Identity()), 1e-12);
  EXPECT_EQ(t0.mode, ActuatorMode::kSafeHold);
  EXPECT_THROW(f.sim.report(f.eph.at(1.0)), std::invalid_argument);
  const ActuatorTick idle = f.step();
  EXPECT_EQ(idle.mode, ActuatorMode::kSafeHold);
  EXPECT_EQ(to_string(idle.mode), "SAFE_HOLD");
  const ActuatorTick tracking = f.step(test::lvlh_hold_command(f.eph, f.model, Quat::Identity(), f.t()));
  ASSERT_TRUE(tracking.command_verdict);
  EXPECT_TRUE(tracking.command_verdict->accepted) << tracking.command_verdict->reason;
  EXPECT_EQ(tracking.mode, ActuatorMode::kTracking);
  EXPECT_EQ(to_string(tracking.mode), "TRACKING");
  EXPECT_TRUE(tracking.safe_hold_reason.empty());
  EXPECT_NEAR(tracking.t_s, 0.2, 1e-12);
}

TEST(ActuatorSim, SettlesFromFiveDegreesIntoTheMinimumOnTimeDeadband) {
  // With the PWM thrusters the error cannot go to zero: demands below t_min/T · τ_max are dropped, so each axis
  // rests where the PD demand is under that level, |θ_i| ≲ θ_db,i (attitude_controller.hpp).
  Fixture f;
  const Quat q_B_L = frames::q_B_L_from_ypr({180.0, 0.0, 0.0});  // −XVV
  const AttitudeCommand c0 = test::lvlh_hold_command(f.eph, f.model, q_B_L, 0.0);
  const Vec3 theta0 = math::deg_to_rad(5.0) * Vec3(-0.5, 1.0, 2.0).normalized();
  f.sim.reset(0.0, math::propagate_constant_rate(c0.q_B_I, theta0, 1.0), c0.w_B);
  const Vec3 db = min_on_time_deadband_rad(f.sim.gains(), f.model.min_on_time_s, kDt);
  Vec3 worst = Vec3::Zero();
  double propellant_at_settle = 0.0;
  const double settle_s = 1500.0, end_s = 3000.0;  // settle bound as in the ideal-actuator test (slew ≈ 1000 s)
  while (f.t() < end_s - 1e-9) {
    const AttitudeCommand c = test::lvlh_hold_command(f.eph, f.model, q_B_L, f.t());
    const ActuatorTick tick = f.step(c);
    ASSERT_EQ(tick.mode, ActuatorMode::kTracking);
    if (tick.t_s > settle_s) {
      const AttitudeCommand ref = test::lvlh_hold_command(f.eph, f.model, q_B_L, tick.t_s);
      const Vec3 theta = -math::rotation_vector(ref.q_B_I, tick.q_B_I);
      worst = worst.cwiseMax(theta.cwiseAbs());
    } else {
      propellant_at_settle = tick.propellant_used_kg;
    }
  }
  // The edge is crossed by at most the drift of one cycle plus the cross-axis kick of another couple's
  // minimum pulse through the products of inertia (a few % of θ_db): allow 25 % over θ_db per axis.
  for (int i = 0; i < 3; ++i) EXPECT_LT(worst(i), 1.25 * db(i)) << "axis " << i;
  EXPECT_LT(math::rad_to_deg(worst.norm()), 0.5);
  // (Holding −XVV costs what the gravity gradient on the products of inertia demands, ~1.4 g/s, mostly roll.)
  std::printf("[ measured ] PWM hold error per axis %.4f %.4f %.4f deg (deadband %.4f %.4f %.4f), recovery %.3f kg, "
              "hold %.3f kg / %.0f s\n",
              math::rad_to_deg(worst(0)), math::rad_to_deg(worst(1)), math::rad_to_deg(worst(2)), math::rad_to_deg(db(0)),
              math::rad_to_deg(db(1)), math::rad_to_deg(db(2)), propellant_at_settle,
              f.sim.state().propellant_used_kg - propellant_at_settle, end_s - settle_s);
}

TEST(ActuatorSim, EntersSafeHoldOnCommandLossAndHoldsTheLvlhAttitude) {
  Fixture f;
  // Track a slow yaw relative to LVLH for 20 s, then the planner goes silent.
  const double yaw_rate = math::deg_to_rad(0.05);
  const auto command_at = [&](double t) {
    const Quat q_B_L = Quat(Eigen::AngleAxisd(-yaw_rate * t, Vec3::UnitZ()));
    AttitudeCommand c = test::lvlh_hold_command(f.eph, f.model, q_B_L, t);
    c.w_B += Vec3(0, 0, yaw_rate);
    return c;
  };
  const AttitudeCommand c0 = command_at(0.0);
  f.sim.reset(0.0, c0.q_B_I, c0.w_B);
  double last_command_t = 0.0;
  while (f.t() < 20.0 - 1e-9) {
    last_command_t = f.t();
    ASSERT_EQ(f.step(command_at(last_command_t)).mode, ActuatorMode::kTracking);
  }
  const double timeout = f.sim.options().command_timeout_s;
  ActuatorTick tick;
  // Still tracking while t_k − t_cmd ≤ timeout (the reference is extrapolated), safe hold right after.
  while (f.t() - last_command_t <= timeout + 1e-9) {
    tick = f.step();
    EXPECT_EQ(tick.mode, ActuatorMode::kTracking) << "t_k = " << tick.t_s - kDt;
  }
  tick = f.step();
  ASSERT_EQ(tick.mode, ActuatorMode::kSafeHold);
  EXPECT_NE(tick.safe_hold_reason.find("command timeout"), std::string::npos) << tick.safe_hold_reason;
  ASSERT_TRUE(f.sim.state().hold_q_B_L);
  const Quat held = *f.sim.state().hold_q_B_L;
  // The latched attitude is the one the body had when the hold began (within one cycle's motion).
  EXPECT_LT(math::attitude_error_rad(held, tick.q_B_L), 2.0 * yaw_rate * kDt + 1e-4);

  // Ten minutes later: still in safe hold, within the deadband box of the latched LVLH attitude, and at rest
  // in LVLH (the yaw rate it had has been braked).
  const Vec3 db = min_on_time_deadband_rad(f.sim.gains(), f.model.min_on_time_s, kDt);
  double worst_after_brake = 0.0;
  const double t_hold = f.t();
  while (f.t() < t_hold + 600.0) {
    tick = f.step();
    ASSERT_EQ(tick.mode, ActuatorMode::kSafeHold);
    if (tick.t_s > t_hold + 300.0) worst_after_brake = std::max(worst_after_brake, math::attitude_error_rad(held, tick.q_B_L));
  }
  // Braking 0.05°/s of yaw at the yaw couples' 7e-5 rad/s² lets the body coast ~0.01° past the latch; the loop
  // then returns to within the deadband box (|θ_db| = 0.13°).
  EXPECT_LT(worst_after_brake, 1.25 * db.norm());
  const ephem::EphemerisSnapshot now = f.eph.at(tick.t_s);
  const Vec3 w_BL_B = tick.w_B - tick.q_B_I * now.w_LI_I;
  EXPECT_LT(w_BL_B.norm(), 1e-5);  // ≪ 0.05°/s = 8.7e-4 rad/s
  // A new command ends the hold.
  EXPECT_EQ(f.step(test::lvlh_hold_command(f.eph, f.model, held, f.t())).mode, ActuatorMode::kTracking);
}

TEST(ActuatorSim, InvalidCommandsAreRejectedWithReasonsAndChangeNothing) {
  Fixture f;
  const AttitudeState s0 = lvlh_hold_state(f.eph.at(0.0), Quat::Identity());
  f.sim.reset(0.0, s0.q_B_I, s0.w_B);
  f.step(test::lvlh_hold_command(f.eph, f.model, Quat::Identity(), 0.0));
  const AttitudeCommand good = test::lvlh_hold_command(f.eph, f.model, Quat::Identity(), f.t());

  struct Case {
    const char* what;
    AttitudeCommand command;
    const char* reason_contains;
  };
  std::vector<Case> cases;
  const auto with = [&](const char* what, const char* reason, auto mutate) {
    AttitudeCommand c = good;
    mutate(c);
    cases.push_back({what, c, reason});
  };
  with("NaN quaternion", "not finite", [](AttitudeCommand& c) { c.q_B_I.w() = NAN; });
  with("infinite quaternion", "not finite", [](AttitudeCommand& c) { c.q_B_I.x() = INFINITY; });
  with("non-unit quaternion", "not a unit quaternion", [](AttitudeCommand& c) { c.q_B_I.coeffs() *= 1.0 + 2e-6; });
  with("zero quaternion", "not a unit quaternion", [](AttitudeCommand& c) { c.q_B_I.coeffs().setZero(); });
  with("NaN rate", "w_B is not finite", [](AttitudeCommand& c) { c.w_B.y() = NAN; });
  with("absurd rate", "exceeds the bound", [](AttitudeCommand& c) { c.w_B = Vec3(0, 0, 1.0); });
  with("NaN acceleration", "wdot_B is not finite", [](AttitudeCommand& c) { c.wdot_B.x() = NAN; });
  with("absurd acceleration", "exceeds the bound", [](AttitudeCommand& c) { c.wdot_B = Vec3(0.1, 0, 0); });
  with("infinite torque", "tau_ff_B is not finite", [](AttitudeCommand& c) { c.tau_ff_B.z() = -INFINITY; });
  with("NaN time", "time is not finite", [](AttitudeCommand& c) { c.t_s = NAN; });
  with("older than accepted", "older than the latest accepted", [](AttitudeCommand& c) { c.t_s = -5.0; });
  with("far future", "ahead of the simulator time", [](AttitudeCommand& c) { c.t_s += 1e6; });

  for (const Case& k : cases) {
    const ActuatorSimState before = f.sim.state();
    const CommandVerdict v = f.sim.submit(k.command);
    EXPECT_FALSE(v.accepted) << k.what;
    EXPECT_NE(v.reason.find(k.reason_contains), std::string::npos) << k.what << ": " << v.reason;
    EXPECT_TRUE(same_state(before, f.sim.state())) << k.what;
  }
  // Within tolerance is accepted (normalised before use).
  AttitudeCommand nearly = good;
  nearly.q_B_I.coeffs() *= 1.0 + 5e-7;
  EXPECT_TRUE(f.sim.submit(nearly).accepted);

  // Through step(): the verdict is reported and the simulator keeps tracking the previous command.
  AttitudeCommand bad = test::lvlh_hold_command(f.eph, f.model, Quat::Identity(), f.t() + kDt);
  bad.q_B_I.w() = NAN;
  f.step();
  const ActuatorTick tick = f.step(bad);
  ASSERT_TRUE(tick.command_verdict);
  EXPECT_FALSE(tick.command_verdict->accepted);
  EXPECT_EQ(tick.mode, ActuatorMode::kTracking);
  EXPECT_TRUE(tick.q_B_I.coeffs().allFinite());
}

TEST(ActuatorSim, FutureCommandsWaitForTheirTick) {
  Fixture f;
  const AttitudeState s0 = lvlh_hold_state(f.eph.at(0.0), Quat::Identity());
  f.sim.reset(0.0, s0.q_B_I, s0.w_B);
  ASSERT_TRUE(f.sim.submit(test::lvlh_hold_command(f.eph, f.model, Quat::Identity(), 0.3)).accepted);
  EXPECT_EQ(f.step().mode, ActuatorMode::kSafeHold);  // t_k = 0
  EXPECT_EQ(f.step().mode, ActuatorMode::kSafeHold);  // t_k = 0.1
  EXPECT_EQ(f.step().mode, ActuatorMode::kSafeHold);  // t_k = 0.2
  EXPECT_EQ(f.step().mode, ActuatorMode::kTracking);  // t_k = 0.3
  EXPECT_DOUBLE_EQ(f.sim.state().active_command->t_s, 0.3);
}

TEST(ActuatorSim, OutputsAreConsistentAndPropellantComesFromOnTimes) {
  Fixture f;
  const AttitudeCommand c0 = test::lvlh_hold_command(f.eph, f.model, Quat::Identity(), 0.0);
  // 1° off in roll so the roll couple fires.
  f.sim.reset(0.0, math::propagate_constant_rate(c0.q_B_I, Vec3(math::deg_to_rad(1.0), 0, 0), 1.0), c0.w_B);
  double sum = 0.0;
  for (int k = 0; k < 50; ++k) {
    const ActuatorTick tick = f.step(test::lvlh_hold_command(f.eph, f.model, Quat::Identity(), f.t()));
    EXPECT_NEAR(tick.propellant_tick_kg, f.model.firing_mass_flow_kg_per_s() * tick.on_time_s.sum(), 1e-15);
    sum += tick.propellant_tick_kg;
    EXPECT_NEAR(tick.propellant_used_kg, sum, 1e-12);
    // The applied torque is the cycle average of ±τ_max over the on-time; the command is saturated.
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(tick.tau_cmd_B(i)), f.model.max_torque_nm()(i));
      EXPECT_NEAR(std::abs(tick.tau_applied_B(i)), f.model.max_torque_nm()(i) * tick.on_time_s(i) / kDt, 1e-9);
    }
    const ephem::EphemerisSnapshot e = f.eph.at(tick.t_s);
    EXPECT_LT(math::attitude_error_rad(tick.q_B_L * e.q_L_I, tick.q_B_I), 1e-9);
    EXPECT_LT(math::attitude_error_rad(frames::q_B_L_from_ypr(tick.ypr), tick.q_B_L), 1e-9);
  }
  EXPECT_GT(sum, 0.0);
  EXPECT_EQ(f.sim.state().propellant_used_kg, sum);
}

TEST(ActuatorSim, TheBodyFeelsTheFullCoupleDuringThePulseOnly) {
  // Environment off, reference = the state at rest with a feed-forward of half the roll couple: the PD adds
  // nothing at the first tick, so the roll couple fires for exactly half the cycle and J Δw = τ_max · T/2.
  SpacecraftModel model = test::torque_free(test::iss_model());
  const auto eph = test::beta0_ephemeris();
  ActuatorSimCore sim(model);
  sim.reset(0.0, Quat::Identity(), Vec3::Zero());
  AttitudeCommand c;
  c.t_s = 0.0;
  c.tau_ff_B = Vec3(0.5 * model.max_torque_nm()(0), 0, 0);
  const ActuatorTick tick = sim.step(eph.at(0.0), orbit_sampler(eph), c, kDt);
  EXPECT_DOUBLE_EQ(tick.on_time_s(0), 0.05);
  const Vec3 H = model.inertia_kg_m2 * tick.w_B;
  // w × J w over 0.1 s at |w| ~ 1e-7 rad/s is ~1e-7 N·m·s: the impulse is exact to that.
  EXPECT_LT((H - Vec3(model.max_torque_nm()(0) * 0.05, 0, 0)).norm(), 1e-6);
  EXPECT_NEAR(tick.propellant_tick_kg, model.jet_thrust_n * 0.05 / (model.isp_s * 9.80665), 1e-15);
}

TEST(ActuatorSim, BadStepsAreRejectedClearly) {
  Fixture f;
  f.sim.reset(10.0, Quat::Identity(), Vec3::Zero());
  EXPECT_THROW(f.sim.step(f.eph.at(11.0), f.orbit_at, std::nullopt, kDt), std::invalid_argument);
  EXPECT_THROW(f.sim.step(f.eph.at(10.0), f.orbit_at, std::nullopt, 0.0), std::invalid_argument);
  try {
    f.sim.step(f.eph.at(10.0), f.orbit_at, std::nullopt, 0.01);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("minimum on-time"), std::string::npos) << e.what();
  }
  EXPECT_THROW(f.sim.reset(NAN, Quat::Identity(), Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(f.sim.reset(0.0, Quat(0, 0, 0, 0), Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(f.sim.reset(0.0, Quat(1.001, 0, 0, 0), Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(f.sim.reset(0.0, Quat::Identity(), Vec3(NAN, 0, 0)), std::invalid_argument);
  ActuatorSimOptions no_timeout;
  no_timeout.command_timeout_s = 0.0;
  EXPECT_THROW(ActuatorSimCore(f.model, no_timeout), std::invalid_argument);
}
