// Eigenaxis baseline (docs/design.md §8): geometry, boundary conditions, kinematic consistency, inverse dynamics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "planning/eigenaxis.hpp"
#include "planning_test_models.hpp"
#include "spacecraft/thrusters.hpp"

using namespace gnc;
using namespace gnc::planning;
using math::Quat;
using math::Vec3;

namespace {

EigenaxisManeuver make(const Quat& q0, const Quat& qf, RotationDirection dir = RotationDirection::kShortWay,
                       double t0 = 0.0, double duration_s = 93.0 * 60.0) {
  EigenaxisRequest r;
  r.q_B_L0 = q0;
  r.q_B_Lf = qf;
  r.t0_s = t0;
  r.duration_s = duration_s;
  r.direction = dir;
  return EigenaxisManeuver(r, test::iss_model(), test::beta0());
}

// An integrator written here, independent of gnc_spacecraft's dynamics code: Eigen quaternion algebra,
// math::quat_derivative_wxyz, Euler's equation with J⁻¹ from an LU solve, and gravity gradient as
// 3μ/r⁵ (R_B_I r) × J (R_B_I r) (r instead of the nadir unit vector: the sign and the norm cancel).
struct IndependentBody {
  Quat q;
  Vec3 w;
};

IndependentBody integrate_open_loop(const EigenaxisManeuver& m, const spacecraft::SpacecraftModel& model,
                                    const ephem::EphemerisModel& eph, double t0, double span, double h) {
  const math::Mat3& J = model.inertia_kg_m2;
  const double mu = test::iss_config().orbit.earth.mu_m3_per_s2;
  using Vec7 = Eigen::Matrix<double, 7, 1>;
  // The planned acceleration steps at the phase boundaries; integrate each phase separately with the torque
  // of that phase (its left limit at the segment end), or RK4's last stage would sample the next phase.
  const auto f = [&](double t, double seg_end, const Vec7& x) {
    const Quat q = Quat(x(0), x(1), x(2), x(3)).normalized();
    const Vec3 w = x.tail<3>();
    const Vec3 r_B = q.toRotationMatrix() * eph.orbit().state(t).r_I;
    const double r = r_B.norm();
    const Vec3 tau_gg = 3.0 * mu / std::pow(r, 5) * r_B.cross(J * r_B);
    const Vec3 tau = m.at(std::min(t, seg_end - 1e-9)).tau_ctrl_B + tau_gg - w.cross(J * w);
    Vec7 dx;
    dx.head<4>() = math::quat_derivative_wxyz(q, w);
    dx.tail<3>() = J.lu().solve(tau);
    return dx;
  };
  const ReferencePoint r0 = m.at(t0);
  Vec7 x;
  x << r0.q_B_I.w(), r0.q_B_I.x(), r0.q_B_I.y(), r0.q_B_I.z(), r0.w_B;
  std::vector<double> cuts = {t0};
  for (double b : {m.t0_s() + m.profile().accelerate_end_s(), m.t0_s() + m.profile().decelerate_start_s()})
    if (b > t0 && b < t0 + span) cuts.push_back(b);
  cuts.push_back(t0 + span);
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const double a = cuts[c], b = cuts[c + 1];
    const int n = static_cast<int>(std::ceil((b - a) / h));
    const double step = (b - a) / n;
    for (int k = 0; k < n; ++k) {
      const double t = a + k * step, hh = step / 2;
      const Vec7 k1 = f(t, b, x), k2 = f(t + hh, b, x + hh * k1), k3 = f(t + hh, b, x + hh * k2),
                 k4 = f(t + step, b, x + step * k3);
      x += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return {Quat(x(0), x(1), x(2), x(3)).normalized(), x.tail<3>()};
}

}  // namespace

TEST(Eigenaxis, YawFlipTurnsAboutBodyZEitherWay) {
  const EigenaxisRotation s = eigenaxis_rotation(test::plus_xvv(), test::minus_xvv(), RotationDirection::kShortWay);
  const EigenaxisRotation l = eigenaxis_rotation(test::plus_xvv(), test::minus_xvv(), RotationDirection::kLongWay);
  EXPECT_NEAR(s.angle_rad, math::kPi, 1e-12);
  EXPECT_NEAR(l.angle_rad, math::kPi, 1e-12);
  EXPECT_NEAR(std::abs(s.axis_B.z()), 1.0, 1e-12);
  EXPECT_LT((s.axis_B + l.axis_B).norm(), 1e-12);  // mirror paths: +180° and −180° of yaw
  // A generic pair: short ≤ 180°, long = 360° − short about the opposite axis.
  const Quat a = frames::q_B_L_from_ypr({10, 20, 30}), b = frames::q_B_L_from_ypr({-40, 5, 60});
  const EigenaxisRotation gs = eigenaxis_rotation(a, b, RotationDirection::kShortWay);
  const EigenaxisRotation gl = eigenaxis_rotation(a, b, RotationDirection::kLongWay);
  EXPECT_LE(gs.angle_rad, math::kPi);
  EXPECT_NEAR(gs.angle_rad + gl.angle_rad, math::kTwoPi, 1e-12);
  EXPECT_NEAR(gs.angle_rad, math::attitude_error_rad(a, b), 1e-12);
  EXPECT_LT((gs.axis_B + gl.axis_B).norm(), 1e-12);
}

TEST(Eigenaxis, ReferenceStartsAndEndsExactlyOnTheTargetsAtRestInLvlh) {
  const std::vector<std::pair<Quat, Quat>> pairs = {
      {test::plus_xvv(), test::minus_xvv()},
      {test::minus_xvv(), test::plus_xvv()},
      {frames::q_B_L_from_ypr({10, 20, 30}), frames::q_B_L_from_ypr({-40, 5, 60})},
      {test::plus_xvv(), frames::q_B_L_from_ypr({0, 160, 0})}};
  for (const auto& [q0, qf] : pairs)
    for (auto dir : {RotationDirection::kShortWay, RotationDirection::kLongWay}) {
      const EigenaxisManeuver m = make(q0, qf, dir, 1234.5, 2400.0);
      const ReferencePoint start = m.at(m.t0_s()), end = m.at(m.tf_s());
      EXPECT_LT(math::attitude_error_rad(start.q_B_L, q0), 1e-12);
      EXPECT_LT(math::attitude_error_rad(end.q_B_L, qf), 1e-9);
      EXPECT_EQ(start.w_BL_B, Vec3::Zero());
      EXPECT_EQ(end.w_BL_B, Vec3::Zero());
      // Inertial rate = LVLH rate at both ends; q_B_I = q_B_L q_L_I.
      const ephem::EphemerisSnapshot e = test::beta0().at(m.tf_s());
      EXPECT_LT((end.w_B - end.q_B_I * e.w_LI_I).norm(), 1e-15);
      EXPECT_LT(math::attitude_error_rad(end.q_B_I, qf * e.q_L_I), 1e-9);
      // Holds outside the maneuver.
      EXPECT_LT(math::attitude_error_rad(m.at(m.t0_s() - 100.0).q_B_L, q0), 1e-12);
      EXPECT_LT(math::attitude_error_rad(m.at(m.tf_s() + 100.0).q_B_L, qf), 1e-9);
    }
}

TEST(Eigenaxis, RateProfileIsContinuousAboutAFixedBodyAxis) {
  const EigenaxisManeuver m = make(test::plus_xvv(), test::minus_xvv());
  const Vec3 e = m.rotation().axis_B;
  const double a = m.profile().coast_rate_rad_per_s() / m.profile().accelerate_end_s();
  for (double s : {0.0, m.profile().accelerate_end_s(), m.profile().decelerate_start_s(), m.profile().duration_s()}) {
    const double eps = 1e-4;
    const Vec3 before = m.at(m.t0_s() + s - eps).w_BL_B, after = m.at(m.t0_s() + s + eps).w_BL_B;
    EXPECT_LT((before - after).norm(), 2.0 * eps * a * 1.0001) << s;
  }
  for (double t : {10.0, 600.0, 3000.0, 5500.0}) {
    const Vec3 w = m.at(t).w_BL_B;
    EXPECT_LT((w - w.dot(e) * e).norm(), 1e-18) << t;  // always about the eigenaxis
  }
}

TEST(Eigenaxis, RatesAndAccelerationsAreTheDerivativesOfTheAttitude) {
  // Independent check of the kinematics: central differences of q_B_I give w_B
  // (q(t+h) q(t−h)⁻¹ = exp(−2h w_B) in the docs/design.md §4 convention), and of w_B give ẇ_B. Truncation is
  // ~h²|ẅ|/6 ≈ 1e-14 rad/s at h = 0.01 s; q_B_I carries ~1e-14 of rounding (orbit → DCM → quaternion), which
  // the quotient over 2h turns into ≲ 1e-12 rad/s (1e-9 of |w|).
  const EigenaxisManeuver m = make(frames::q_B_L_from_ypr({10, 20, 30}), frames::q_B_L_from_ypr({-40, 5, 60}),
                                   RotationDirection::kLongWay, 500.0, 3000.0);
  for (double t : {650.0, 1700.0, 3400.0}) {  // inside the accelerate, coast and decelerate phases
    const double h = 0.01;
    const ReferencePoint a = m.at(t - h), b = m.at(t + h), c = m.at(t);
    const Vec3 w_fd = -math::rotation_vector(a.q_B_I, b.q_B_I) / (2 * h);
    EXPECT_LT((w_fd - c.w_B).norm(), 1e-9 * c.w_B.norm()) << t;
    const Vec3 wdot_fd = (b.w_B - a.w_B) / (2 * h);
    EXPECT_LT((wdot_fd - c.wdot_B).norm(), 1e-7 * c.wdot_B.norm() + 1e-15) << t;
  }
}

TEST(Eigenaxis, InverseDynamicsTorqueReproducesTheReferenceOpenLoop) {
  // Integrate J ẇ = τ_ctrl(t) + τ_gg − w × J w with this file's own integrator from the reference state
  // over spans in each phase and across a phase boundary. RK4 at h = 0.05 s on these slow, smooth torques is
  // accurate to ~1e-16 per step; LVLH's open-loop instability (e-folding ~10 min, docs/design.md §8) amplifies
  // errors by < e over 10 min. A wrong ẇ or torque shows up as ~|Δẇ| t²/2 — 1e-9 rad needs |Δẇ| < 1e-14.
  const auto model = test::iss_model();
  const auto eph = test::beta0();
  const EigenaxisManeuver m = make(test::plus_xvv(), test::minus_xvv());
  for (const auto& [t0, span] : std::vector<std::pair<double, double>>{{0.0, 600.0}, {400.0, 300.0}, {2500.0, 600.0}}) {
    const IndependentBody body = integrate_open_loop(m, model, eph, t0, span, 0.05);
    const ReferencePoint ref = m.at(t0 + span);
    EXPECT_LT(math::attitude_error_rad(body.q, ref.q_B_I), 1e-9) << t0;
    EXPECT_LT((body.w - ref.w_B).norm(), 1e-12) << t0;
  }
}

TEST(Eigenaxis, PredictedPropellantOfTheYawFlipIsAboutFourteenKilograms) {
  const auto model = test::iss_model();
  for (auto dir : {RotationDirection::kShortWay, RotationDirection::kLongWay}) {
    const EigenaxisManeuver m = make(test::plus_xvv(), test::minus_xvv(), dir);
    const double kg = m.predicted_propellant_kg();
    // Quadrature converged: Simpson per phase at 1 s and 0.25 s agree, and a plain midpoint sum at 0.1 s
    // (independent of the phase split; |τ| has kinks at zero crossings) agrees to its O(h²) accuracy.
    EXPECT_NEAR(m.predicted_propellant_kg(0.25), kg, 1e-6 * kg);
    double midpoint = 0.0;
    for (double t = m.t0_s() + 0.05; t < m.tf_s(); t += 0.1)
      midpoint += spacecraft::ideal_propellant_rate_kg_per_s(m.at(t).tau_ctrl_B, model) * 0.1;
    EXPECT_NEAR(midpoint, kg, 1e-4 * kg);
    // docs/design.md §5 sanity figure (≈ 14 kg with the defaults; roll dominates) — a sanity band, not a constant.
    EXPECT_GT(kg, 12.0);
    EXPECT_LT(kg, 16.0);
    Vec3 per_axis = Vec3::Zero();
    const Vec3 w = model.propellant_per_torque_impulse_kg_per_nms();
    for (double t = m.t0_s() + 0.05; t < m.tf_s(); t += 0.1) per_axis += m.at(t).tau_ctrl_B.cwiseAbs().cwiseProduct(w) * 0.1;
    EXPECT_GT(per_axis(0), per_axis(1) + per_axis(2));
    std::printf("[ measured ] +XVV -> -XVV 93 min eigenaxis (%s): %.4f kg (roll %.3f, pitch %.3f, yaw %.3f)\n",
                dir == RotationDirection::kShortWay ? "short way" : "long way", kg, per_axis(0), per_axis(1),
                per_axis(2));
  }
}

TEST(Eigenaxis, SampledTrajectoryCarriesTheControlTorque) {
  const EigenaxisManeuver m = make(test::plus_xvv(), test::minus_xvv(), RotationDirection::kShortWay, 0.0, 600.0);
  const trajectory::Trajectory traj = m.sample(7.0);
  ASSERT_EQ(traj.size(), 87u);  // 0, 7, …, 595, then 600
  EXPECT_EQ(traj.front().t_s, 0.0);
  EXPECT_EQ(traj.back().t_s, 600.0);
  for (const auto& s : traj) {
    const ReferencePoint r = m.at(s.t_s);
    EXPECT_EQ(s.tau_B, r.tau_ctrl_B);
    EXPECT_EQ(s.w_B, r.w_B);
    EXPECT_LT(math::attitude_error_rad(s.q_B_I, r.q_B_I), 1e-15);
    EXPECT_TRUE(s.sunlit);  // first 10 minutes after orbit noon at β = 0
  }
  const spacecraft::AttitudeCommand c = to_command(m.at(100.0));
  EXPECT_EQ(c.t_s, 100.0);
  EXPECT_EQ(c.tau_ff_B, m.at(100.0).tau_ctrl_B);
  EXPECT_GE(c.q_B_I.w(), 0.0);
}

TEST(Eigenaxis, BadRequestsAreRejectedClearly) {
  EXPECT_THROW(make(test::plus_xvv(), test::minus_xvv(), RotationDirection::kShortWay, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(make(test::plus_xvv(), test::minus_xvv(), RotationDirection::kShortWay, NAN, 60.0), std::invalid_argument);
  EXPECT_THROW(make(Quat(NAN, 0, 0, 0), test::minus_xvv()), std::invalid_argument);
  EXPECT_THROW(make(Quat(0, 0, 0, 0), test::minus_xvv()), std::invalid_argument);
  try {
    make(test::plus_xvv(), test::plus_xvv(), RotationDirection::kLongWay);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("long way"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(make(test::plus_xvv(), test::plus_xvv()));  // a hold
  const EigenaxisManeuver m = make(test::plus_xvv(), test::minus_xvv());
  EXPECT_THROW(m.sample(0.0), std::invalid_argument);
  EXPECT_THROW(m.predicted_propellant_kg(-1.0), std::invalid_argument);
}
