// OPM (docs/design.md §8) on the default model: +XVV → −XVV in 93 min from orbit noon at β = 0.
#include <gtest/gtest.h>

#include <cstdio>

#ifndef OPEN_LOOP_SEGMENTS
#define OPEN_LOOP_SEGMENTS 744
#endif

#include "optimal_test_support.hpp"
#include "planning/eigenaxis.hpp"
#include "spacecraft/thrusters.hpp"

using namespace gnc;
using namespace gnc::planning;
using optimal::Algorithm;

namespace {

double eigenaxis_kg(const spacecraft::SpacecraftModel& model, const ephem::EphemerisModel& eph, double t0) {
  EigenaxisRequest er;
  er.q_B_L0 = test::plus_xvv();
  er.q_B_Lf = test::minus_xvv();
  er.t0_s = t0;
  return EigenaxisManeuver(er, model, eph).predicted_propellant_kg();
}

}  // namespace

// Converged at the default mesh, cheaper than the eigenaxis, flown closed loop by the actuator simulator onto
// −XVV, and doubling the mesh moves the propellant < 1 %.
TEST(Opm, YawFlipConvergesBeatsEigenaxisAndFliesClosedLoop) {
  const auto model = test::iss_model();
  const auto eph = test::beta0();
  const auto rq = test::yaw_flip_request(Algorithm::kOpm, 93, 0);
  const optimal::PlanResult r = optimal::plan(rq, model, eph);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_TRUE(r.status == "Solve_Succeeded" || r.status == "Solved_To_Acceptable_Level") << r.status;
  ASSERT_TRUE(r.plan);
  EXPECT_EQ(r.starts, 2);
  EXPECT_GE(r.starts_agreed, 1);
  const optimal::OptimalPlan& plan = *r.plan;
  // The plan's own |u⁺ − u⁻| propellant equals the L1 cost: the split is complementary at the optimum.
  EXPECT_NEAR(plan.propellant_kg(), r.propellant_kg, 1e-3 * r.propellant_kg);

  const double eig = eigenaxis_kg(model, eph, plan.t0_s());
  EXPECT_LT(r.propellant_kg, eig);

  // The torque the plan streams (quadratic through node and midpoint controls) costs what the NLP counted: with
  // the interpolants of u⁺ and u⁻ kept ≥ 0, Simpson's rule on them is exact, so ∫ Σ|τ_i|/(L_i Isp g0) dt of the
  // streamed control equals the L1 cost; only the 0.1 s rectangle sum below and u⁺·u⁻ ≠ 0 inside a segment
  // (which can only lower |u| below u⁺ + u⁻) separate them. Before that constraint the NLP put impulses on nodes
  // whose interpolant swings to the opposite sign: 1.16 kg counted, 1.55 kg streamed.
  double streamed_kg = 0.0;
  for (double t = plan.t0_s() + 0.05; t < plan.tf_s(); t += 0.1)
    streamed_kg += spacecraft::ideal_propellant_rate_kg_per_s(plan.control_torque_B(t), model) * 0.1;
  EXPECT_LE(streamed_kg, r.propellant_kg * 1.003);
  EXPECT_GT(streamed_kg, r.propellant_kg * 0.97);

  // Closed loop through the actuator simulator's core (PWM, minimum on-time, controller).
  const optimal::ClosedLoopFlight fl = optimal::fly_closed_loop([&](double t) { return plan.at(t); }, plan.t0_s(),
                                                                plan.tf_s(), rq.q_B_Lf, model, eph);
  EXPECT_TRUE(fl.tracked_throughout);
  EXPECT_LT(fl.final_attitude_error_deg, 0.5);
  EXPECT_LT(fl.propellant_kg, eig);
  // The streamed feed-forward's ideal L1 over the ticks is the same integral (10 Hz rectangle sum).
  EXPECT_NEAR(fl.feedforward_ideal_kg, streamed_kg, 0.01 * streamed_kg);

  const optimal::MeshCheck mesh = optimal::mesh_check(rq, r, model, eph);
  EXPECT_TRUE(mesh.doubled_converged) << mesh.status;
  EXPECT_LT(mesh.relative_change, 0.01);

  std::printf("[ measured ] OPM %.4f kg (eigenaxis %.3f kg, ratio %.4f), %d iterations, %.2f s, %d/%d starts agreed; "
              "closed loop %.4f kg, end error %.3f deg, max tracking %.3f deg; mesh %d->%d: %.4f -> %.4f kg (%.3f %%)\n",
              r.propellant_kg, eig, r.propellant_kg / eig, r.iterations, r.solve_time_s, r.starts_agreed, r.starts,
              fl.propellant_kg, fl.final_attitude_error_deg,
              fl.max_tracking_error_deg, mesh.segments, mesh.doubled_segments, mesh.propellant_kg,
              mesh.doubled_propellant_kg, 100.0 * mesh.relative_change);
}

// Re-integrated open loop by an independent RK4 over the transcription's controls, the plan ends within 0.5° of
// −XVV and the envelope holds along the path. The open-loop motion is unstable (errors e-fold in ~10 min,
// docs/design.md §8), ~e⁹ over 93 min, and the L1 optimum's controls switch abruptly (bang–off–bang), where a
// quadratic control interpolant is only O(h) accurate. Measured end misses: 8.3° / 4.9° / 1.0° / 0.10° at
// 93 / 186 / 372 / 744 segments; this check therefore uses 744 (the default mesh is what flies closed loop).
TEST(Opm, OpenLoopReintegrationMeetsTheFinalAttitudeAndTheEnvelope) {
  constexpr int kOpenLoopSegments = OPEN_LOOP_SEGMENTS;
  const auto model = test::iss_model();
  const auto eph = test::beta0();
  const auto rq = test::yaw_flip_request(Algorithm::kOpm, kOpenLoopSegments, 0);
  const optimal::PlanResult r = optimal::solve_single_start(rq, model, eph, 0);
  ASSERT_TRUE(r.converged) << r.status;
  const optimal::OptimalPlan& plan = *r.plan;
  const trajectory::Trajectory path = test::reintegrate_open_loop(plan, model, eph);
  const double final_err_deg =
      math::rad_to_deg(math::attitude_error_rad(test::q_B_L_of(path.back()), test::minus_xvv()));
  EXPECT_LT(final_err_deg, 0.5);
  // Envelope at the 1-minute re-integration nodes: enforced at every collocation point, so along the
  // re-integrated path it can only be exceeded by the re-integration's drift (< 0.5°, and < 0.5° over the
  // 93-min path means < 1e-3 deg/s in rate).
  double max_tilt = 0.0, max_rate = 0.0;
  for (const auto& x : path) {
    max_tilt = std::max(max_tilt, test::nadir_tilt_deg(x));
    max_rate = std::max(max_rate, test::rate_rel_lvlh_deg_per_s(x, eph));
  }
  EXPECT_LE(max_tilt, rq.envelope.max_nadir_tilt_deg + 0.5);
  EXPECT_LE(max_rate, rq.envelope.max_rate_rel_lvlh_deg_per_s + 1e-3);

  std::printf("[ measured ] N=%d open-loop end error %.3f deg, max tilt %.2f deg, max rel rate %.4f deg/s\n",
              kOpenLoopSegments, final_err_deg, max_tilt, max_rate);
}

// A primal–dual warm start of a slightly moved request (start 30 s later, i.e. a re-plan) needs fewer iterations
// than a cold solve of the same request from the eigenaxis.
TEST(Opm, WarmStartNeedsFewerIterationsThanCold) {
  const auto model = test::iss_model();
  const auto eph = test::beta0();
  auto rq = test::yaw_flip_request(Algorithm::kOpm, 40, 0);
  const optimal::PlanResult first = optimal::solve_single_start(rq, model, eph, 0);
  ASSERT_TRUE(first.converged) << first.status;
  rq.start = {optimal::StartTime::Kind::kAt, first.plan->t0_s() + 30.0};
  const optimal::PlanResult cold = optimal::solve_single_start(rq, model, eph, 0);
  const optimal::PlanResult warm = optimal::replan(rq, model, eph, first.warm_start);
  ASSERT_TRUE(cold.converged) << cold.status;
  ASSERT_TRUE(warm.converged) << warm.status;
  EXPECT_LT(warm.iterations, cold.iterations);
  // Same local optimum (LVLH-relative dynamics are autonomous on a circular orbit: a 30 s shift barely moves it).
  EXPECT_NEAR(warm.propellant_kg, cold.propellant_kg, 0.01 * cold.propellant_kg);
  std::printf("[ measured ] N=40 re-plan: cold %d iterations (%.3f s), warm %d iterations (%.3f s); %.4f / %.4f kg\n",
              cold.iterations, cold.solve_time_s, warm.iterations, warm.solve_time_s, cold.propellant_kg,
              warm.propellant_kg);
}

// A plan rebuilt from its solution vector (checkpoint restore, MPI ranks) is the same plan at every t; a vector
// from another grid is refused with both counts, never re-interpreted.
TEST(Opm, RebuiltFromItsSolutionVectorIsTheSamePlan) {
  const auto model = test::iss_model();
  const auto eph = test::beta0();
  auto rq = test::yaw_flip_request(Algorithm::kOpm, 20, 0);
  const optimal::PlanResult solved = optimal::solve_single_start(rq, model, eph, 0);
  ASSERT_TRUE(solved.converged) << solved.status;
  const auto rebuilt = optimal::rebuild_plan(rq, false, solved.plan->variables(), model, eph);
  for (double t = solved.plan->t0_s(); t <= solved.plan->tf_s(); t += 97.0) {
    const ReferencePoint a = solved.plan->at(t), b = rebuilt->at(t);
    EXPECT_EQ(a.q_B_I.coeffs(), b.q_B_I.coeffs()) << "t=" << t;
    EXPECT_EQ(a.w_B, b.w_B) << "t=" << t;
  }
  EXPECT_EQ(rebuilt->propellant_kg(), solved.plan->propellant_kg());
  rq.segments = 21;
  try {
    (void)optimal::rebuild_plan(rq, false, solved.plan->variables(), model, eph);
    ADD_FAILURE() << "a 20-segment solution was accepted on a 21-segment grid";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(std::to_string(solved.plan->variables().size())), std::string::npos) << what;
  }
}

TEST(OptimalRequest, BadRequestsAreRejectedClearly) {
  const auto model = test::iss_model();
  const auto eph = test::beta0();
  const auto base = test::yaw_flip_request(Algorithm::kOpm, 20, 0);
  const auto message = [&](optimal::PlanRequest rq) -> std::string {
    try {
      optimal::plan(rq, model, eph);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  auto rq = base;
  rq.duration_s = 100.0 * 60.0;
  EXPECT_NE(message(rq).find("longer than one orbit"), std::string::npos) << message(rq);
  rq = base;
  rq.torque_bound_nm = math::Vec3(325.0, 0.0, 3900.0);
  EXPECT_NE(message(rq).find("torque bounds"), std::string::npos);
  rq = base;
  rq.q_B_Lf = frames::q_B_L_from_ypr({0.0, 60.0, 0.0});  // 60° pitch: outside the 45° nadir-tilt envelope
  EXPECT_NE(message(rq).find("envelope infeasible"), std::string::npos) << message(rq);
  rq = base;
  rq.envelope.max_rate_rel_lvlh_deg_per_s = 0.0;
  EXPECT_NE(message(rq).find("rate limit"), std::string::npos);
  rq = base;
  rq.q_B_L0 = math::Quat(0.0, 0.0, 0.0, 0.0);
  EXPECT_NE(message(rq).find("q_B_L0"), std::string::npos);
  rq = base;
  rq.algorithm = Algorithm::kTcopm;
  rq.thermal.min_angle_deg = 330.0;  // the sun turns ≤ (0.2°/s + n) · 20 min ≈ 317° in the body
  EXPECT_NE(message(rq).find("unreachable"), std::string::npos) << message(rq);
  // A warm start of another shape is refused rather than silently used.
  optimal::WarmStart w;
  w.algorithm = Algorithm::kOpm;
  w.segments = 10;
  w.point.x.assign(10, 0.0);
  EXPECT_THROW(optimal::replan(base, model, eph, w), std::invalid_argument);
}
