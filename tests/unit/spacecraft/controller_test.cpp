// The attitude controller (docs/design.md §9): gains from the inertia, sign, convergence from a 5° error.
#include <gtest/gtest.h>

#include <cmath>

#include "hold_reference.hpp"
#include "spacecraft/actuator_sim.hpp"
#include "spacecraft/attitude_controller.hpp"
#include "test_models.hpp"

using namespace gnc;
using namespace gnc::spacecraft;

TEST(AttitudeController, GainsComeFromTheInertiaAndTheStatedBandwidth) {
  const SpacecraftModel model = test::iss_model();
  const ControllerDesign d;  // ωn = 0.15 rad/s, ζ = 0.7
  const ControllerGains g = design_controller(model, d);
  const Mat3 J_axes = model.inertia_kg_m2.diagonal().asDiagonal();
  EXPECT_LT((g.kp_nm_per_rad() - d.bandwidth_rad_per_s * d.bandwidth_rad_per_s * J_axes).norm(), 1e-6);
  EXPECT_LT((g.kd_nm_s_per_rad - 2.0 * d.damping_ratio * d.bandwidth_rad_per_s * J_axes).norm(), 1e-6);
  EXPECT_EQ(g.tau_max_nm, model.max_torque_nm());
  // The documented min-on-time deadband at 10 Hz: 0.4 τ_max / (ωn² J_ii) = 0.013°, 0.105°, 0.074°.
  const Vec3 db = min_on_time_deadband_rad(g, model.min_on_time_s, 0.1);
  EXPECT_NEAR(math::rad_to_deg(db(0)), 0.0130, 0.0005);
  EXPECT_NEAR(math::rad_to_deg(db(1)), 0.1047, 0.0005);
  EXPECT_NEAR(math::rad_to_deg(db(2)), 0.0743, 0.0005);
  EXPECT_THROW(design_controller(model, {0.0, 0.7}), std::invalid_argument);
  EXPECT_THROW(design_controller(model, {0.1, -1.0}), std::invalid_argument);
}

TEST(AttitudeController, TorqueOpposesTheErrorAndIsSaturatedPerAxis) {
  const SpacecraftModel model = test::iss_model();
  const ControllerGains g = design_controller(model);
  AttitudeReference ref;  // identity, at rest, no feed-forward
  // Body turned by a small +0.001 rad about x from the reference: R_B_I = R_x(0.001) frame rotation.
  const AttitudeState s{Quat(Eigen::AngleAxisd(-1e-3, Vec3::UnitX())), Vec3::Zero()};
  const ControlOutput out = attitude_control(g, ref, s);
  EXPECT_NEAR(out.attitude_error_B_rad(0), 1e-3, 1e-12);
  EXPECT_LT(out.tau_demand_B(0), 0.0);
  // 1 mrad of roll is beyond the linear range: the attitude term asks for the slew limit w_max, i.e. a demand
  // of Kd w_max = (2ζ)² ½ τ_max = 0.98 τ_max; with a rate error in the same sense it saturates.
  EXPECT_NEAR(out.tau_cmd_B(0), -g.kd_nm_s_per_rad(0, 0) * g.max_correction_rate_rad_per_s(0), 1e-9);
  EXPECT_NEAR(out.tau_cmd_B(0), -0.98 * g.tau_max_nm(0), 1e-9);
  const ControlOutput moving = attitude_control(g, ref, {s.q_B_I, Vec3(1e-4, 0, 0)});
  EXPECT_EQ(moving.tau_cmd_B(0), -g.tau_max_nm(0));
  EXPECT_LT(moving.tau_demand_B(0), -g.tau_max_nm(0));
  // A small error inside the linear range is exactly the PD law.
  const AttitudeState tiny{Quat(Eigen::AngleAxisd(-1e-6, Vec3::UnitY())), Vec3(0, 2e-7, 0)};
  const ControlOutput lin = attitude_control(g, ref, tiny);
  const double expected = -(g.kp_nm_per_rad()(1, 1) * 1e-6 + g.kd_nm_s_per_rad(1, 1) * 2e-7);
  EXPECT_NEAR(lin.tau_cmd_B(1), expected, 1e-9 * std::abs(expected));
}

TEST(AttitudeController, DrivesAFiveDegreeErrorBelowFiveHundredthsOfADegree) {
  // Ideal (unquantised) actuator: the saturated torque demand applied over each 0.1 s cycle. Reference:
  // +XVV held in LVLH at orbit noon, β = 0; the body starts 5° off about a skewed axis, at the LVLH rate.
  const SpacecraftModel model = test::iss_model();
  const ControllerDesign design;
  const ControllerGains g = design_controller(model, design);
  const auto eph = test::beta0_ephemeris();
  const OrbitSampler orbit_at = orbit_sampler(eph);
  const Quat q_B_L = Quat::Identity();
  const AttitudeCommand c0 = test::lvlh_hold_command(eph, model, q_B_L, 0.0);
  const Vec3 theta0 = math::deg_to_rad(5.0) * Vec3(1.0, -2.0, 1.5).normalized();
  AttitudeState s{math::propagate_constant_rate(c0.q_B_I, theta0, 1.0), c0.w_B};

  // Bound: the attitude loop slews each axis at most at w_max,i, so the slowest axis needs
  // |θ0,i| / w_max,i; braking and the linear tail (time constant 1/(ζωn) ≈ 9.5 s, from the rate-limit
  // boundary at ~0.03–0.26° down to 0.05°) add a few tens of seconds — allow 20 / (ζωn) for them.
  double slew_s = 0.0;
  for (int i = 0; i < 3; ++i) slew_s = std::max(slew_s, std::abs(theta0(i)) / g.max_correction_rate_rad_per_s(i));
  const double bound_s = slew_s + 20.0 / (design.damping_ratio * design.bandwidth_rad_per_s);

  const double dt = 0.1;
  double reached_s = -1.0, max_rate_error = 0.0, last_rate_error = 0.0;
  for (int k = 0; k * dt <= bound_s + 600.0; ++k) {
    const double t = k * dt;
    const AttitudeCommand c = test::lvlh_hold_command(eph, model, q_B_L, t);
    const ControlOutput out = attitude_control(g, {c.q_B_I, c.w_B, c.tau_ff_B}, s);
    last_rate_error = out.rate_error_B_rad_per_s.norm();
    max_rate_error = std::max(max_rate_error, last_rate_error);
    const double err_deg = math::rad_to_deg(out.attitude_error_B_rad.norm());
    if (reached_s < 0.0 && err_deg < 0.05) reached_s = t;
    if (reached_s >= 0.0) {
      EXPECT_LT(err_deg, 0.05) << "left the 0.05° ball at t = " << t;
    }
    s = propagate_attitude(model, s, t, dt, out.tau_cmd_B, orbit_at, 0.05);
  }
  ASSERT_GE(reached_s, 0.0);
  EXPECT_LE(reached_s, bound_s);
  // Stable rates: never faster than the slew limit (plus the braking overshoot of one cycle's torque).
  EXPECT_LT(max_rate_error, 1.2 * g.max_correction_rate_rad_per_s.norm());
  EXPECT_LT(last_rate_error, 1e-6);
  std::printf("[ measured ] 5 deg -> 0.05 deg in %.1f s (bound %.1f s), max rate error %.3e rad/s\n", reached_s,
              bound_s, max_rate_error);
}
