// PWM thruster couples (docs/design.md §5, §9): on-times, minimum on-time, propellant from on-times.
#include <gtest/gtest.h>

#include "spacecraft/thrusters.hpp"
#include "test_models.hpp"

using namespace gnc;
using namespace gnc::spacecraft;

namespace {

constexpr double kCycle = 0.1;  // 10 Hz

}  // namespace

TEST(ThrusterPwm, OnTimeIsTheTorqueFractionOfTheCycle) {
  const SpacecraftModel model = test::iss_model();
  const Vec3 tau_max = model.max_torque_nm();
  EXPECT_EQ(tau_max, Vec3(325.0, 3900.0, 3900.0));  // F L_i with F = 130 N, L = (2.5, 30, 30) m
  const ThrusterFiring f =
      pulse_width_modulate(Vec3(0.5 * tau_max(0), -0.75 * tau_max(1), 0.0), tau_max, kCycle, model.min_on_time_s);
  EXPECT_DOUBLE_EQ(f.on_time_s(0), 0.05);
  EXPECT_DOUBLE_EQ(f.on_time_s(1), 0.075);
  EXPECT_EQ(f.on_time_s(2), 0.0);
  EXPECT_EQ(f.direction, Vec3(1, -1, 0));
  // The body feels ±τ_max while the couple fires, nothing after.
  EXPECT_EQ(firing_torque_B(f, tau_max, 0.01), Vec3(tau_max(0), -tau_max(1), 0));
  EXPECT_EQ(firing_torque_B(f, tau_max, 0.06), Vec3(0, -tau_max(1), 0));
  EXPECT_EQ(firing_torque_B(f, tau_max, 0.08), Vec3::Zero());
  // The cycle average is the command when no pulse is dropped or capped.
  EXPECT_LT((cycle_average_torque_B(f, tau_max, kCycle) - Vec3(0.5 * tau_max(0), -0.75 * tau_max(1), 0)).norm(), 1e-12);
  // Capped at the full cycle.
  EXPECT_DOUBLE_EQ(pulse_width_modulate(Vec3(-5.0 * tau_max(0), 0, 0), tau_max, kCycle, 0.04).on_time_s(0), kCycle);
}

TEST(ThrusterPwm, PulsesShorterThanTheMinimumOnTimeAreDropped) {
  const SpacecraftModel model = test::iss_model();
  const Vec3 tau_max = model.max_torque_nm();
  const double t_min = model.min_on_time_s;  // 40 ms: 40 % of a 10 Hz cycle
  // Just below and just above t_min / T of τ_max on every axis.
  const ThrusterFiring below = pulse_width_modulate(0.399 * tau_max, tau_max, kCycle, t_min);
  EXPECT_EQ(below.on_time_s, Vec3::Zero());
  EXPECT_EQ(below.direction, Vec3::Zero());
  EXPECT_EQ(firing_propellant_kg(below, model), 0.0);
  const ThrusterFiring above = pulse_width_modulate(-0.401 * tau_max, tau_max, kCycle, t_min);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(above.on_time_s(i), 0.0401, 1e-15);
  EXPECT_EQ(above.direction, Vec3(-1, -1, -1));
}

TEST(ThrusterPwm, PropellantOfAConstantCommandEqualsTheClosedForm) {
  // N cycles of a constant command above the minimum pulse: each couple fires t_on = |τ|/τ_max · T per cycle,
  // so Δm = N Σ F t_on / (Isp g0) — which is also the docs/design.md §5 law ṁ = Σ |τ_i| / (L_i Isp g0) over N T.
  const SpacecraftModel model = test::iss_model();
  const Vec3 tau_max = model.max_torque_nm();
  const Vec3 tau_cmd(200.0, -2500.0, 1700.0);
  const int N = 600;
  double used = 0.0;
  for (int k = 0; k < N; ++k) used += firing_propellant_kg(pulse_width_modulate(tau_cmd, tau_max, kCycle, 0.04), model);
  const double g0 = 9.80665;
  double closed_form = 0.0;
  for (int i = 0; i < 3; ++i)
    closed_form += N * model.jet_thrust_n * (std::abs(tau_cmd(i)) / tau_max(i) * kCycle) / (model.isp_s * g0);
  EXPECT_NEAR(used, closed_form, 1e-12 * closed_form);
  const double design_law = ideal_propellant_rate_kg_per_s(tau_cmd, model) * N * kCycle;
  EXPECT_NEAR(used, design_law, 1e-12 * design_law);
  // A command that is dropped every cycle costs nothing, whatever its duration.
  double dropped = 0.0;
  for (int k = 0; k < N; ++k)
    dropped += firing_propellant_kg(pulse_width_modulate(0.3 * tau_max, tau_max, kCycle, 0.04), model);
  EXPECT_EQ(dropped, 0.0);
}

TEST(ThrusterPwm, BadArgumentsAreRejectedClearly) {
  const Vec3 tau_max(325.0, 3900.0, 3900.0);
  EXPECT_THROW(pulse_width_modulate(Vec3(NAN, 0, 0), tau_max, kCycle, 0.04), std::invalid_argument);
  EXPECT_THROW(pulse_width_modulate(Vec3::Zero(), Vec3(0, 1, 1), kCycle, 0.04), std::invalid_argument);
  EXPECT_THROW(pulse_width_modulate(Vec3::Zero(), tau_max, 0.0, 0.04), std::invalid_argument);
  try {
    pulse_width_modulate(Vec3::Zero(), tau_max, 0.01, 0.04);  // 100 Hz with 40 ms pulses
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("minimum on-time"), std::string::npos) << e.what();
  }
}
