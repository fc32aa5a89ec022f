// Environment torques against closed forms (docs/design.md §5).
#include <gtest/gtest.h>

#include <cmath>

#include "frames/euler.hpp"
#include "spacecraft/environment_torques.hpp"
#include "spacecraft/orbit_sampler.hpp"
#include "test_models.hpp"

using namespace gnc;
using namespace gnc::spacecraft;

namespace {

const Mat3 kDiagonalJ = Vec3(2.554e7, 3.794e7, 5.348e7).asDiagonal();

struct Geometry {
  OrbitSample orbit;
  Quat q_L_I;
  double n2 = 0.0;  // μ / r³
};

Geometry at_orbit_noon() {
  const auto eph = test::beta0_ephemeris();
  const ephem::EphemerisSnapshot s = eph.at(0.0);
  Geometry g;
  g.orbit = {s.orbit.r_I, s.orbit.v_I};
  g.q_L_I = s.q_L_I;
  const double r = s.orbit.r_I.norm();
  g.n2 = test::iss_config().orbit.earth.mu_m3_per_s2 / (r * r * r);
  return g;
}

Quat body_in_lvlh(const Geometry& g, double yaw_deg, double pitch_deg, double roll_deg) {
  return frames::q_B_L_from_ypr({yaw_deg, pitch_deg, roll_deg}) * g.q_L_I;
}

}  // namespace

TEST(EnvironmentTorque, AtmosphereFollowsTheExponentialLaw) {
  const config::AeroParams& aero = test::iss_config().aero;
  EXPECT_DOUBLE_EQ(atmosphere_density_kg_per_m3(aero.rho0_altitude_m, aero), aero.rho0_kg_per_m3);
  const double h = aero.rho0_altitude_m + aero.scale_height_m;
  EXPECT_NEAR(atmosphere_density_kg_per_m3(h, aero), aero.rho0_kg_per_m3 / std::exp(1.0), 1e-12 * aero.rho0_kg_per_m3);
  // docs/design.md §5: ρ(415 km) ≈ 2.9e-12 kg/m³ with the default ρ0, h0, H.
  EXPECT_NEAR(atmosphere_density_kg_per_m3(415.0e3, aero), 2.88e-12, 0.02e-12);
}

TEST(EnvironmentTorque, GravityGradientVanishesWithPrincipalAxesAlongNadir) {
  const Geometry g = at_orbit_noon();
  const double mu = test::iss_config().orbit.earth.mu_m3_per_s2;
  // Diagonal inertia, body = LVLH (nadir on body +z) or any 90°/180° relabelling of it.
  for (const auto& ypr : {Vec3(0, 0, 0), Vec3(180, 0, 0), Vec3(90, 0, 0), Vec3(0, 90, 0), Vec3(0, 0, -90)}) {
    const Quat q = body_in_lvlh(g, ypr(0), ypr(1), ypr(2));
    const Vec3 tau = gravity_gradient_torque_B<double>(kDiagonalJ, mu, to_wxyz(q), g.orbit.r_I);
    EXPECT_LT(tau.norm(), 1e-9) << ypr.transpose();
  }
  // The ISS inertia (products kept) with a principal axis on nadir: rotate its principal frame onto LVLH.
  const Mat3& J = test::iss_config().spacecraft.inertia_kg_m2;
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(J);
  Mat3 P = eig.eigenvectors();  // columns: principal axes in body components
  if (P.determinant() < 0) P.col(0) *= -1.0;
  // R_B_L = P maps the LVLH (= principal frame) components to body components.
  const Quat q_B_I = Quat(P) * g.q_L_I;
  EXPECT_LT(gravity_gradient_torque_B<double>(J, mu, to_wxyz(q_B_I), g.orbit.r_I).norm(), 1e-9);
  // ... while LVLH itself is not an equilibrium for the ISS (docs/design.md §5: roll dominates).
  EXPECT_GT(gravity_gradient_torque_B<double>(J, mu, to_wxyz(g.q_L_I), g.orbit.r_I).norm(), 1.0);
}

TEST(EnvironmentTorque, GravityGradientMatchesThreeNSquaredClosedForm) {
  // Diagonal J, body turned from LVLH by roll φ: nadir in body = (0, sin φ, cos φ), so
  // τ = 3n² ĉ × Jĉ = (3n² (J_zz − J_yy) sin φ cos φ, 0, 0); by pitch θ: nadir = (−sin θ, 0, cos θ),
  // τ = (0, 3n² (J_zz − J_xx) sin θ cos θ, 0). The small-angle forms are 3n² (J_zz − J_yy) φ, 3n² (J_zz − J_xx) θ.
  const Geometry g = at_orbit_noon();
  const double mu = test::iss_config().orbit.earth.mu_m3_per_s2;
  const double Jx = kDiagonalJ(0, 0), Jy = kDiagonalJ(1, 1), Jz = kDiagonalJ(2, 2);
  for (double deg : {-10.0, -1.0, 0.5, 3.0, 25.0}) {
    const double a = math::deg_to_rad(deg);
    const Vec3 roll = gravity_gradient_torque_B<double>(kDiagonalJ, mu, to_wxyz(body_in_lvlh(g, 0, 0, deg)), g.orbit.r_I);
    const Vec3 pitch = gravity_gradient_torque_B<double>(kDiagonalJ, mu, to_wxyz(body_in_lvlh(g, 0, deg, 0)), g.orbit.r_I);
    const double roll_expected = 3.0 * g.n2 * (Jz - Jy) * std::sin(a) * std::cos(a);
    const double pitch_expected = 3.0 * g.n2 * (Jz - Jx) * std::sin(a) * std::cos(a);
    EXPECT_NEAR(roll(0), roll_expected, 1e-9 * std::abs(roll_expected)) << deg;
    EXPECT_NEAR(roll.tail<2>().norm(), 0.0, 1e-9);
    EXPECT_NEAR(pitch(1), pitch_expected, 1e-9 * std::abs(pitch_expected)) << deg;
    EXPECT_NEAR(Vec3(pitch(0), 0, pitch(2)).norm(), 0.0, 1e-9);
    if (std::abs(deg) <= 1.0) {
      // sin a cos a = a (1 − 2a²/3 + …): the small-angle form is good to a² relative.
      EXPECT_NEAR(roll(0), 3.0 * g.n2 * (Jz - Jy) * a, a * a * std::abs(roll(0)));
    }
  }
  // μ/r³ is n² of the circular orbit.
  const double n = 2.0 * math::kPi / test::beta0_ephemeris().orbit().period_s();
  EXPECT_NEAR(g.n2, n * n, 1e-12 * n * n);
}

TEST(EnvironmentTorque, AeroTorqueIsZeroWithoutLeverArmAndCrossProductWithIt) {
  const Geometry g = at_orbit_noon();
  SpacecraftModel model = test::iss_model();
  const Quat q = body_in_lvlh(g, 0, 0, 0);
  model.environment.aero.r_cp_m = Vec3::Zero();
  EXPECT_EQ(aero_torque_B<double>(model.environment, to_wxyz(q), g.orbit), Vec3::Zero());

  // r_cp = 2 m along body +z, body = LVLH so v_B = |v| x̂: F = −D x̂ with D = ½ ρ C_D A |v|², and
  // τ = (0, 0, 2) × (−D, 0, 0) = (0, −2D, 0).
  model.environment.aero.r_cp_m = Vec3(0, 0, 2.0);
  const config::AeroParams& aero = model.environment.aero;
  const double v = g.orbit.v_I.norm();
  const double rho = atmosphere_density_kg_per_m3(g.orbit.r_I.norm() - model.environment.earth_radius_m, aero);
  const double drag = 0.5 * rho * aero.drag_coefficient * aero.area_m2 * v * v;
  const Vec3 expected(0.0, -2.0 * drag, 0.0);
  const Vec3 tau = aero_torque_B<double>(model.environment, to_wxyz(q), g.orbit);
  EXPECT_LT((tau - expected).norm(), 1e-9 * expected.norm());
  EXPECT_LT(expected(1), 0.0);
}

TEST(EnvironmentTorque, SnapshotSamplerFollowsTheOrbitAcrossATick) {
  const auto eph = test::beta0_ephemeris();
  const OrbitSampler from_model = orbit_sampler(eph);
  for (double t0 : {0.0, 1234.5, 5000.0}) {
    const OrbitSampler from_snapshot = orbit_sampler(eph.at(t0));
    for (double dt : {0.0, 0.05, 0.1}) {
      const OrbitSample a = from_model(t0 + dt), b = from_snapshot(t0 + dt);
      // Rigid rotation with LVLH is exact for the circular orbit up to the turn of the orbit normal by
      // Ω̇ dt (~1e-7 rad over 0.1 s): ≪ 1 mm.
      EXPECT_LT((a.r_I - b.r_I).norm(), 1e-3);
      EXPECT_LT((a.v_I - b.v_I).norm(), 1e-6);
    }
  }
}
