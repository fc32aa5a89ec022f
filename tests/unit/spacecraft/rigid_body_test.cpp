// Rigid-body dynamics and the RK4 integrator against invariants and closed forms (docs/design.md §14).
#include <gtest/gtest.h>

#include <cmath>

#include "spacecraft/integrator.hpp"
#include "test_models.hpp"

using namespace gnc;
using namespace gnc::spacecraft;

namespace {

// Nothing acts on the body: the orbit sampler still has to give a point for the (zero) environment.
const OrbitSampler kNowhere = [](double) { return OrbitSample{Vec3(7.0e6, 0, 0), Vec3(0, 7.5e3, 0)}; };

AttitudeState tumble(double rate_scale) {
  return {Quat(Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized())), rate_scale * Vec3(0.6, -0.3, 0.74)};
}

}  // namespace

TEST(RigidBody, QuaternionDerivativeMatchesMathLibrary) {
  const Quat q = Quat(0.3, -0.5, 0.2, 0.78).normalized();
  const Vec3 w(1e-3, -4e-3, 2.5e-3);
  const Eigen::Vector4d expected = math::quat_derivative_wxyz(q, w);
  const QuatWxyzT<double> got = quat_derivative<double>(to_wxyz(q), w);
  EXPECT_LT((got - expected).norm(), 1e-18);
  // rotate_to_body is R_B_I v (Eigen's matrix of q_B_I), also for a non-unit q of the same direction.
  const Vec3 v(3, -1, 2);
  EXPECT_LT((rotate_to_body<double, double>(to_wxyz(q), v) - q.toRotationMatrix() * v).norm(), 1e-14);
  EXPECT_LT((rotate_to_body<double, double>(QuatWxyzT<double>(1.7 * to_wxyz(q)), v) - q.toRotationMatrix() * v).norm(),
            1e-14);
}

TEST(RigidBody, TorqueFreeMotionConservesMomentumAndEnergy) {
  // ISS inertia with products of inertia: an asymmetric top tumbling at ~0.6°/s, far faster than any
  // maneuver, for 20 minutes with 0.1 s substeps (12 000 RK4 steps).
  const SpacecraftModel model = test::torque_free(test::iss_model());
  const AttitudeState s0 = tumble(0.01);
  const Vec3 H0 = angular_momentum_I(model, s0.q_B_I, s0.w_B);
  const double E0 = rotational_energy_j(model, s0.w_B);
  const auto run = [&](double h) {
    return propagate_attitude(model, s0, 0.0, 1200.0, Vec3::Zero(), kNowhere, h);
  };
  const AttitudeState s1 = run(0.1);
  // RK4's local error is ~ (|w| h)^5 / 5! relative: 1e-15 / 120 per step here, so after 1.2e4 steps the
  // invariants drift by < 1e-12 relative; 1e-10 leaves room for rounding in 1.2e4 renormalisations.
  EXPECT_LT((angular_momentum_I(model, s1.q_B_I, s1.w_B) - H0).norm() / H0.norm(), 1e-10);
  EXPECT_LT(std::abs(rotational_energy_j(model, s1.w_B) - E0) / E0, 1e-10);
  EXPECT_NEAR(s1.q_B_I.norm(), 1.0, 1e-14);

  // Fourth order: with steps 10–20× longer (|w| h = 0.01–0.02) the momentum error is measurable, well above
  // rounding, and halving the step divides it by 2⁴ (within 20 %). (The energy error falls faster, ~2⁵.)
  const auto momentum_error = [&](double h) {
    const AttitudeState s = run(h);
    return (angular_momentum_I(model, s.q_B_I, s.w_B) - H0).norm() / H0.norm();
  };
  const double coarse = momentum_error(2.0), fine = momentum_error(1.0);
  ASSERT_GT(fine, 1e-13);
  EXPECT_NEAR(coarse / fine, 16.0, 3.2);
}

TEST(RigidBody, SymmetricBodySpinHasClosedFormPrecession) {
  // J = diag(I, I, I3): Euler's equations give w_x + i w_y = w_t e^{iΩt}, Ω = (I3 − I) w3 / I, w3 constant;
  // in space the body z axis cones about the fixed H at the rate |H| / I.
  const double I = 3.0e7, I3 = 5.0e7;
  const SpacecraftModel model = test::with_inertia(test::torque_free(test::iss_model()), Vec3(I, I, I3).asDiagonal());
  const double w_t = 2e-3, w3 = 5e-3;
  const AttitudeState s0{Quat(Eigen::AngleAxisd(0.4, Vec3(0.3, 1, -0.2).normalized())), Vec3(w_t, 0, w3)};
  const double T = 900.0;
  const AttitudeState s1 = propagate_attitude(model, s0, 0.0, T, Vec3::Zero(), kNowhere, 0.1);

  const double Omega = (I3 - I) * w3 / I;
  const Vec3 w_expected(w_t * std::cos(Omega * T), w_t * std::sin(Omega * T), w3);
  // Global RK4 error here is ~ T (|w| h)^4 |w| / 5! ≈ 1e-17 rad/s; 1e-12 is rounding over 9000 steps.
  EXPECT_LT((s1.w_B - w_expected).norm(), 1e-12);

  const Vec3 H_I = angular_momentum_I(model, s0.q_B_I, s0.w_B);
  const Vec3 z0_I = s0.q_B_I.conjugate() * Vec3::UnitZ();
  const Vec3 z_expected = Eigen::AngleAxisd(H_I.norm() / I * T, H_I.normalized()) * z0_I;
  const Vec3 z1_I = s1.q_B_I.conjugate() * Vec3::UnitZ();
  EXPECT_LT((z1_I - z_expected).norm(), 1e-10);
}

TEST(RigidBody, ConstantTorqueFromRestGivesClosedFormRate) {
  // From rest a constant torque gives w = J⁻¹ τ t; the gyroscopic term is second order:
  // |w × J w| / |τ| ≤ |w|² |J| / |τ| ≈ (5e-6)² · 5.3e7 / 5.5e3 ≈ 2.4e-7 at the end of the pulse.
  const SpacecraftModel model = test::torque_free(test::iss_model());
  const Vec3 tau(325.0, -3900.0, 3900.0);
  const double t = 0.04;
  const AttitudeState s = propagate_attitude(model, AttitudeState{}, 0.0, t, tau, kNowhere, 0.01);
  const Vec3 expected = model.inverse_inertia * tau * t;
  EXPECT_LT((s.w_B - expected).norm(), 1e-6 * expected.norm());
}

TEST(RigidBody, BadIntegrationArgumentsAreRejected) {
  const SpacecraftModel model = test::iss_model();
  EXPECT_THROW(propagate_attitude(model, AttitudeState{}, 0.0, -1.0, Vec3::Zero(), kNowhere, 0.1), std::invalid_argument);
  EXPECT_THROW(propagate_attitude(model, AttitudeState{}, 0.0, 1.0, Vec3::Zero(), kNowhere, 0.0), std::invalid_argument);
  EXPECT_THROW(propagate_attitude(model, AttitudeState{}, 0.0, NAN, Vec3::Zero(), kNowhere, 0.1), std::invalid_argument);
}

TEST(RigidBody, ModelValidationNamesTheProblem) {
  config::SpacecraftParams sc = test::iss_config().spacecraft;
  const config::AeroParams aero = test::iss_config().aero;
  const ephem::EarthModel earth = test::iss_config().orbit.earth;
  sc.inertia_kg_m2(0, 0) = -1.0;
  try {
    make_spacecraft_model(sc, aero, earth);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("positive definite"), std::string::npos) << e.what();
  }
  sc = test::iss_config().spacecraft;
  sc.isp_s = 0.0;
  EXPECT_THROW(make_spacecraft_model(sc, aero, earth), std::invalid_argument);
}
