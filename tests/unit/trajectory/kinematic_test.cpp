#include <gtest/gtest.h>

#include "frames/euler.hpp"
#include "frames/lvlh.hpp"
#include "trajectory/kinematic.hpp"

using namespace gnc;

TEST(Kinematic, HoldTracksLvlhAndBodyRateIsOrbitRate) {
  const auto m = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(20.0));
  const auto q_B_L = frames::q_B_L_from_ypr({180.0, 0.0, 0.0});
  const auto traj = trajectory::sample_profile(m, trajectory::lvlh_hold(q_B_L), 0.0, 600.0, 10.0);
  ASSERT_EQ(traj.size(), 61u);
  EXPECT_DOUBLE_EQ(traj.back().t_s, 600.0);
  const double n = m.orbit().mean_motion_rad_per_s();
  for (const auto& s : traj) {
    const auto q_L_I = frames::q_L_I_from_rv(s.r_I, s.v_I);
    EXPECT_LT(math::attitude_error_rad(s.q_B_I, q_B_L * q_L_I), 1e-12);
    // −XVV: body y = −y_L, so the orbit-rate vector −n ŷ_L reads +n along body y; the nodal regression
    // adds at most |Ω̇| (~1e-6 rad/s) in any axis.
    const double raan_rate = std::abs(m.orbit().raan_rate_rad_per_s());
    EXPECT_NEAR(s.w_B.y(), n, raan_rate);
    EXPECT_NEAR(s.w_B.x(), 0.0, raan_rate);
  }
  // The body rate agrees with the attitude's finite difference (independent of the analytic rate).
  for (std::size_t k = 1; k + 1 < traj.size(); ++k) {
    const math::Vec3 phi = math::rotation_vector(traj[k - 1].q_B_I, traj[k + 1].q_B_I) / 20.0;
    // dR_B_I = −[w×] R_B_I: the rotation vector of q(t+h) q(t−h)^-1 is −w·2h.
    EXPECT_NEAR((phi + traj[k].w_B).norm(), 0.0, 1e-8);
  }
}

TEST(Kinematic, RejectsNonPositiveDurationOrStep) {
  const auto m = ephem::EphemerisModel::synthetic_beta(0.0);
  EXPECT_THROW(trajectory::sample_profile(m, trajectory::lvlh_hold(math::Quat::Identity()), 0.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(trajectory::sample_profile(m, trajectory::lvlh_hold(math::Quat::Identity()), 0.0, 10.0, -1.0), std::invalid_argument);
}
