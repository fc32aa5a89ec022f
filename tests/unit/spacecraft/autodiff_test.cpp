// The dynamics are templates on the scalar so the OPM/TCOPM collocation can take exact derivatives with
// Eigen's AutoDiffScalar (docs/design.md §8): check that they instantiate and agree with central differences.
#include <gtest/gtest.h>

#include <Eigen/Dense>
// AutoDiff needs Eigen/Core first (it does not include it).
#include <unsupported/Eigen/AutoDiff>

#include "spacecraft/rigid_body.hpp"
#include "test_models.hpp"

using namespace gnc;
using namespace gnc::spacecraft;

namespace {

using Derivatives = Eigen::Matrix<double, 10, 1>;  // ∂/∂(x ∈ R⁷, τ_ctrl ∈ R³)
using AD = Eigen::AutoDiffScalar<Derivatives>;

}  // namespace

TEST(DynamicsAutoDiff, JacobianMatchesCentralDifferences) {
  SpacecraftModel model = test::iss_model();
  model.environment.aero.r_cp_m = Vec3(1.5, -3.0, 4.0);  // exercise the aero path too
  const auto eph = test::beta0_ephemeris();
  const ephem::OrbitState o = eph.orbit().state(1000.0);
  const OrbitSample orbit{o.r_I, o.v_I};

  Eigen::Matrix<double, 10, 1> z0;
  const Quat q = Quat(0.8, 0.1, -0.3, 0.5).normalized();
  z0 << q.w(), q.x(), q.y(), q.z(), 1.2e-3, -4e-4, 7e-4, 150.0, -900.0, 2000.0;

  AttitudeStateVectorT<AD> x;
  Vec3T<AD> u;
  for (int i = 0; i < 7; ++i) x(i) = AD(z0(i), 10, i);
  for (int i = 0; i < 3; ++i) u(i) = AD(z0(7 + i), 10, 7 + i);
  const AttitudeStateVectorT<AD> f = attitude_state_derivative<AD>(model, x, u, orbit);

  const auto f_double = [&](const Eigen::Matrix<double, 10, 1>& z) {
    return attitude_state_derivative<double>(model, AttitudeStateVectorT<double>(z.head<7>()),
                                             Vec3T<double>(z.tail<3>()), orbit);
  };
  const AttitudeStateVectorT<double> f0 = f_double(z0);
  for (int r = 0; r < 7; ++r) EXPECT_DOUBLE_EQ(f(r).value(), f0(r));
  for (int c = 0; c < 10; ++c) {
    // Step scaled to the variable; the functions are smooth polynomials/rationals in z, so central
    // differences are accurate to ~h² |f'''| plus rounding ~ε|f|/h.
    const double h = 1e-6 * std::max(1.0, std::abs(z0(c)));
    Eigen::Matrix<double, 10, 1> zp = z0, zm = z0;
    zp(c) += h;
    zm(c) -= h;
    const AttitudeStateVectorT<double> fd = (f_double(zp) - f_double(zm)) / (2.0 * h);
    for (int r = 0; r < 7; ++r) {
      const double scale = std::max(1e-12, std::abs(fd(r)));
      EXPECT_NEAR(f(r).derivatives()(c), fd(r), 1e-6 * scale + 1e-15) << "row " << r << " col " << c;
    }
  }

  // Inverse dynamics instantiate too (the OPM's torque from a state and an acceleration).
  const Vec3T<AD> tau = inverse_dynamics_torque_B<AD>(model, QuatWxyzT<AD>(x.head<4>()), Vec3T<AD>(x.tail<3>()),
                                                      Vec3T<AD>(u / AD(1e8)), orbit);
  EXPECT_TRUE(std::isfinite(tau(0).value()));
  EXPECT_EQ(tau(0).derivatives().size(), 10);
}
