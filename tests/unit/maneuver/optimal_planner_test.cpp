// maneuver::OptimalPlanner, PlanningWorker and the executive's planning state (issue 5 item 4): what the attitude
// planner service does with an OPM/TCOPM request, without DDS. A fake sim clock stands in for the lockstep clock.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "../planning/planning_test_models.hpp"
#include "maneuver/executive.hpp"
#include "maneuver/optimal_planner.hpp"

using namespace gnc;
using namespace gnc::maneuver;

namespace {

ResolvedRequest resolved(const std::string& algorithm, double t0_s, double duration_min = 93.0) {
  ManeuverRequest r{"m1", "", "-XVV", algorithm, duration_min, "t=" + std::to_string(t0_s)};
  const auto eph = planning::test::beta0();
  auto v = resolve(r, planning::test::plus_xvv(), 0.0, 0.1, eph, Envelope{});
  if (auto* why = std::get_if<std::string>(&v)) throw std::runtime_error(*why);
  return std::get<ResolvedRequest>(v);
}

OptimalPlanner planner(const OptimalOptions& o = {}) {
  return OptimalPlanner(planning::test::iss_model(), planning::test::beta0(), planning::test::iss_config().thermal, o);
}

OptimalJob job_of(const OptimalPlanner& p, const ResolvedRequest& r, bool now = false) {
  auto v = p.prepare(r, now);
  if (auto* why = std::get_if<std::string>(&v)) throw std::runtime_error(*why);
  return std::get<OptimalJob>(v);
}

}  // namespace

TEST(ManeuverRequest, OptimalNowStartsAfterTheLead) {
  const auto eph = planning::test::beta0();
  ManeuverRequest r{"a", "", "-XVV", "opm", 93.0, "now"};
  const auto v = resolve(r, planning::test::plus_xvv(), 100.0, 0.1, eph, Envelope{}, 600.0);
  ASSERT_TRUE(std::holds_alternative<ResolvedRequest>(v)) << std::get<std::string>(v);
  EXPECT_DOUBLE_EQ(std::get<ResolvedRequest>(v).t0_s, 700.0);
  // The eigenaxis keeps its next-tick start.
  r.algorithm = "eigenaxis";
  EXPECT_DOUBLE_EQ(std::get<ResolvedRequest>(resolve(r, planning::test::plus_xvv(), 100.0, 0.1, eph, Envelope{})).t0_s, 100.1);
}

TEST(ManeuverOptimal, InvalidRequestsAreRejectedBeforeSolving) {
  const auto p = planner();
  // Longer than one orbit (92.9 min): the library's validation, as one line.
  auto v = p.prepare(resolved("opm", 600.0, 120.0), false);
  ASSERT_TRUE(std::holds_alternative<std::string>(v));
  EXPECT_NE(std::get<std::string>(v).find("longer than one orbit"), std::string::npos) << std::get<std::string>(v);
  // A boundary attitude outside the 45-deg nadir-tilt envelope.
  ResolvedRequest r = resolved("opm", 600.0);
  r.to = frames::parse_attitude("ypr:0,60,0");
  v = p.prepare(r, false);
  ASSERT_TRUE(std::holds_alternative<std::string>(v));
  EXPECT_NE(std::get<std::string>(v).find("envelope"), std::string::npos) << std::get<std::string>(v);
}

TEST(ManeuverOptimal, WarmCompatibilityNeedsSameShape) {
  const auto p = planner();
  const auto a = job_of(p, resolved("opm", 600.0)).plan_request;
  auto b = a;
  b.start.t_s += 1000.0;  // a different start is still compatible
  EXPECT_TRUE(warm_compatible(a, b));
  b.duration_s -= 60.0;
  EXPECT_FALSE(warm_compatible(a, b));
  b = a;
  b.algorithm = planning::optimal::Algorithm::kTcopm;
  EXPECT_FALSE(warm_compatible(a, b));
  b = a;
  b.q_B_Lf = planning::test::plus_xvv();
  EXPECT_FALSE(warm_compatible(a, b));
}

// The service's path end to end: cold OPM solve + closed-loop screening gives a plan that starts at the requested
// time, costs less than the eigenaxis closed loop, ends within 0.5 deg; a compatible re-plan is warm and needs
// fewer iterations than the cold multi-start's kept solve; a late t=S is rejected; a late `now` is re-timed.
TEST(ManeuverOptimal, OpmSolveScreenWarmReplanAndStartRules) {
  auto p = planner();
  const double t0 = 600.0;
  const auto job = job_of(p, resolved("opm", t0));
  EXPECT_FALSE(job.warm);
  const OptimalOutcome cold = p.run(job, [] { return 0.0; }, nullptr);
  ASSERT_TRUE(cold.plan) << cold.reason;
  EXPECT_FALSE(cold.warm);
  EXPECT_DOUBLE_EQ(cold.plan->t0_s(), t0);
  EXPECT_DOUBLE_EQ(cold.plan->tf_s(), t0 + 93 * 60.0);
  EXPECT_LT(cold.flown_kg, cold.eigenaxis_kg);
  EXPECT_LE(cold.final_error_deg, 0.5);
  EXPECT_DOUBLE_EQ(cold.plan->screening.predicted_propellant_kg, cold.flown_kg);
  // The reference the executive streams is the plan's: the start and end attitudes are the request's.
  EXPECT_LT(math::rad_to_deg(math::attitude_error_rad(cold.plan->reference(t0).q_B_L, planning::test::plus_xvv())), 1e-6);
  EXPECT_LT(math::rad_to_deg(math::attitude_error_rad(cold.plan->reference(t0 + 5580.0).q_B_L, planning::test::minus_xvv())), 1e-3);
  EXPECT_LE(cold.plan->screening.verdict.size(), 160u);

  p.remember(cold);
  const auto again = job_of(p, resolved("opm", t0));  // the same maneuver re-planned (e.g. after an abort)
  ASSERT_TRUE(again.warm);
  EXPECT_EQ(again.warm_from, "m1");
  const OptimalOutcome warm = p.run(again, [] { return 0.0; }, nullptr);
  ASSERT_TRUE(warm.plan) << warm.reason;
  EXPECT_TRUE(warm.warm);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_NEAR(warm.planned_kg, cold.planned_kg, 0.01 * cold.planned_kg);  // the same problem: the same optimum

  // t=S that the clock has passed by the time the plan is ready: rejected, nothing to fly.
  const OptimalOutcome late = p.run(again, [t0] { return t0 + 100.0; }, nullptr);
  EXPECT_FALSE(late.plan);
  EXPECT_NE(late.reason.find("no longer ahead"), std::string::npos) << late.reason;
  // `now`: re-timed once after the clock, by a warm re-plan.
  auto now_job = again;
  now_job.retime_if_late = true;
  const double clock = t0 + 100.0;
  const OptimalOutcome retimed = p.run(now_job, [clock] { return clock; }, nullptr);
  ASSERT_TRUE(retimed.plan) << retimed.reason;
  EXPECT_TRUE(retimed.retimed);
  EXPECT_GE(retimed.plan->t0_s(), clock + 0.1 + p.options().ready_margin_s - 1e-9);
  std::printf("[ measured ] cold: %.2f s solve + %.2f s screen, %d it, planned %.3f kg, flown %.3f kg, eigenaxis %.2f kg, "
              "end %.3f deg; warm: %.2f s solve, %d it\n",
              cold.solve_s, cold.screen_s, cold.iterations, cold.planned_kg, cold.flown_kg, cold.eigenaxis_kg,
              cold.final_error_deg, warm.solve_s, warm.iterations);
}

// Cancel during the solve: the worker's outcome is dropped and the thread ends within a few Ipopt iterations.
TEST(ManeuverWorker, CancelStopsTheSolveAndDropsItsOutcome) {
  auto p = planner();
  const auto job = job_of(p, resolved("opm", 600.0));
  std::atomic<int> finished{0};
  PlanningWorker w([&] { ++finished; });
  w.start("m1", [&](const std::atomic<bool>* cancel) { return p.run(job, [] { return 0.0; }, cancel); });
  EXPECT_EQ(w.active(), std::optional<std::string>("m1"));
  EXPECT_THROW(w.start("m2", [](const std::atomic<bool>*) { return OptimalOutcome{}; }), std::logic_error);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto t_cancel = std::chrono::steady_clock::now();
  EXPECT_TRUE(w.cancel());
  EXPECT_FALSE(w.active());
  // A new job may start at once, on its own thread.
  w.start("m3", [](const std::atomic<bool>*) { OptimalOutcome o; o.id = "m3"; o.reason = "test"; return o; });
  std::optional<OptimalOutcome> got;
  for (int i = 0; i < 500 && !got; ++i) {
    got = w.take();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(got);
  EXPECT_EQ(got->id, "m3");
  while (finished < 2 && std::chrono::steady_clock::now() - t_cancel < std::chrono::seconds(10))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_cancel).count();
  EXPECT_EQ(finished, 2);
  // The cancelled solve stops at its next iteration, but a closed-loop screening already running is not
  // interruptible: bounded by one screening (well under 2 s on this model).
  EXPECT_LT(stop_s, 3.0);
  EXPECT_FALSE(w.take());  // the cancelled outcome never comes back
}

TEST(ManeuverExecutive, PlanningKeepsTheHoldAndAbortEndsIt) {
  const auto& cfg = planning::test::iss_config();
  Executive ex(planning::test::iss_model(), planning::test::beta0(), cfg.thermal, planning::test::plus_xvv(), "hold", {});
  ex.begin_planning("m1");
  EXPECT_EQ(ex.busy(), std::optional<std::string>("m1"));
  EXPECT_NE(ex.busy_reason().find("being planned"), std::string::npos);
  EXPECT_TRUE(ex.hold("h", "", 1.0).has_value());  // refused while planning
  const auto tick = ex.at_tick(1.0);
  EXPECT_FALSE(tick.maneuvering);
  EXPECT_EQ(tick.context_id, "hold");
  const auto r = ex.abort("ab", 1.1);
  ASSERT_EQ(r.index(), 0u);
  EXPECT_EQ(std::get<0>(r), "m1");
  EXPECT_FALSE(ex.busy());
  EXPECT_EQ(ex.abort("ab2", 1.2).index(), 1u);  // nothing left to abort
}
