// TCOPM (docs/design.md §8): the documented case where every OPM optimum fails the SSV rate test and the TCOPM passes.
//
// +XVV → −XVV, 93 min, β = −75° (|β| > β* = 69.9°: the whole orbit is sunlit, so no eclipse can hide a slow sun;
// in LVLH hold the sun moves at only n cos β ≈ 1.0 deg/min), starting 25 min after orbit noon. The OPM's two
// mirror-image optima (yawing through +180° or −180°) both fail there — measured while building this test:
// minimum sunlit 20-min averages ≈ 0.95 and 1.07 deg/min against 1.67 — whereas from orbit noon at β = ±75° one
// of the two mirrors passes (1.71 deg/min), which is why the start is moved off noon.
#include <gtest/gtest.h>

#include <cstdio>

#include "optimal_test_support.hpp"

using namespace gnc;
using namespace gnc::planning;
using optimal::Algorithm;

TEST(Tcopm, EveryOpmOptimumFailsTheRateTestWhereTheTcopmPassesWithEveryWindowMet) {
  const auto model = test::iss_model();
  const auto eph = test::beta_deg(-75.0);
  const double t0 = eph.next_orbit_noon(0.0) + 25.0 * 60.0;
  const thermal::SsvThresholds th;

  auto opm_rq = test::yaw_flip_request(Algorithm::kOpm, 93, 1);
  opm_rq.start = {optimal::StartTime::Kind::kAt, t0};
  const optimal::PlanResult opm = optimal::plan(opm_rq, model, eph);
  ASSERT_TRUE(opm.converged) << opm.status;
  int opm_optima = 0;
  for (const optimal::StartReport& s : opm.start_reports) {
    if (!s.plan) continue;
    ++opm_optima;
    const thermal::SsvReport rep = optimal::ssv_of(s.plan->sample(1.0), th);
    EXPECT_TRUE(rep.rate_ssv) << s.name << " passes the rate test: min " << rep.min_forward_avg_rate_deg_per_min.value_or(-1);
    std::printf("[ measured ] OPM optimum %-26s %.4f kg, min sunlit 20-min avg %.3f deg/min\n", s.name.c_str(),
                s.propellant_kg, rep.min_forward_avg_rate_deg_per_min.value_or(-1.0));
  }
  EXPECT_GE(opm_optima, 2);  // both mirrors at least

  auto rq = opm_rq;
  rq.algorithm = Algorithm::kTcopm;
  const optimal::PlanResult tc = optimal::plan(rq, model, eph);
  ASSERT_TRUE(tc.converged) << tc.status;
  ASSERT_TRUE(tc.plan && tc.thermal);
  const optimal::OptimalPlan& plan = *tc.plan;
  // The TCOPM's feasible set is the OPM's with the window rows added, so it cannot be cheaper than the best OPM (the
  // planner stops its other continuation chains once one reaches that bound): a cheaper TCOPM would mean the OPM
  // starts missed a better optimum. Both are solved to Ipopt tol 1e-7 on a ~1 kg objective: 1e-4 relative is slack.
  EXPECT_GE(tc.propellant_kg, opm.propellant_kg * (1.0 - 1e-4));

  // Every fully sunlit window's constraint holds on the plan's own S interpolant (to Ipopt's tolerance).
  const std::vector<optimal::SunlitWindow> windows = optimal::thermal_windows(plan.transcription(), eph);
  ASSERT_FALSE(windows.empty());
  const double threshold = math::deg_to_rad(rq.thermal.min_angle_deg + rq.thermal.margin_deg);
  for (const optimal::SunlitWindow& w : windows)
    EXPECT_GE(plan.sun_integral_rad(w.t_end_s) - plan.sun_integral_rad(w.t_start_s), threshold - 1e-6) << w.t_start_s;

  // ...and the SSV rate test (sample-to-sample angles, docs/design.md §6) passes on the planned path and on the path the
  // actuator simulator actually flies.
  const thermal::SsvReport planned = optimal::ssv_of(plan.sample(1.0), th);
  EXPECT_FALSE(planned.rate_ssv) << planned.min_forward_avg_rate_deg_per_min.value_or(-1);
  const optimal::ClosedLoopFlight fl = optimal::fly_closed_loop([&](double t) { return plan.at(t); }, plan.t0_s(),
                                                                plan.tf_s(), rq.q_B_Lf, model, eph);
  const thermal::SsvReport flown = optimal::ssv_of(fl.flown, th);
  EXPECT_FALSE(flown.rate_ssv) << flown.min_forward_avg_rate_deg_per_min.value_or(-1);
  EXPECT_LT(fl.final_attitude_error_deg, 0.5);
  std::printf("[ measured ] TCOPM %.4f kg = %.3f x OPM %.4f kg; %zu windows, min window %.2f deg (threshold %.2f); "
              "planned min avg %.3f, flown min avg %.3f deg/min, flown dwell %.1f min; flown %.4f kg; %d iterations, "
              "%.2f s\n",
              tc.propellant_kg, tc.propellant_kg / opm.propellant_kg, opm.propellant_kg, windows.size(),
              tc.thermal->min_window_angle_deg, tc.thermal->threshold_deg,
              planned.min_forward_avg_rate_deg_per_min.value_or(-1), flown.min_forward_avg_rate_deg_per_min.value_or(-1),
              flown.max_cone_dwell_min, fl.propellant_kg, tc.iterations, tc.solve_time_s);
}
