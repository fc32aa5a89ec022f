// The actuator simulator (PWM thrusters, minimum on-time) flying the eigenaxis reference: +XVV → −XVV in
// 93 min from orbit noon at β = 0 (issue 3, 6a offline). Final attitude and propellant against the plan.
#include <gtest/gtest.h>

#include <cmath>

#include "planning/eigenaxis.hpp"
#include "planning_test_models.hpp"
#include "spacecraft/actuator_sim.hpp"
#include "spacecraft/rigid_body.hpp"

using namespace gnc;
using namespace gnc::planning;
using math::Quat;
using math::Vec3;

namespace {

constexpr double kDt = 0.1;  // 10 Hz (docs/design.md §3 default)

// How much the ideal propellant can move when the body rides anywhere inside the min-on-time deadband box
// instead of on the reference (attitude_controller.hpp: |θ_i| ≲ θ_db,i). The offset rotates the needed
// torque between axes — the yaw and pitch torques (tens of N·m) leak into the weak 2.5 m roll arm — and it is
// correlated with the torque signs (the error parks on the edge the torque pushes it to), so take, per axis
// and per instant, the worst corner of the box: ∫ Σ_i w_i max_corners (|τ'_i| − |τ_i|) dt.
double deadband_riding_bound_kg(const EigenaxisManeuver& m, const spacecraft::SpacecraftModel& model,
                                const ephem::EphemerisModel& eph, const Vec3& db) {
  const Vec3 w = model.propellant_per_torque_impulse_kg_per_nms();
  double bound = 0.0;
  const double h = 1.0;
  for (double t = m.t0_s() + 0.5 * h; t < m.tf_s(); t += h) {
    const ReferencePoint r = m.at(t);
    const ephem::OrbitState o = eph.orbit().state(t);
    Vec3 worst = Vec3::Zero();
    for (int c = 0; c < 8; ++c) {
      const Vec3 theta((c & 1) ? db(0) : -db(0), (c & 2) ? db(1) : -db(1), (c & 4) ? db(2) : -db(2));
      const Quat d = math::propagate_constant_rate(Quat::Identity(), theta, 1.0);  // offset body frame
      const Vec3 tau = spacecraft::inverse_dynamics_torque_B(model, d * r.q_B_I, d * r.w_B, d * r.wdot_B,
                                                             spacecraft::OrbitSample{o.r_I, o.v_I});
      worst = worst.cwiseMax(tau.cwiseAbs() - r.tau_ctrl_B.cwiseAbs());
    }
    bound += worst.dot(w) * h;
  }
  return bound;
}

int torque_sign_changes(const EigenaxisManeuver& m) {
  int changes = 0;
  Vec3 prev = m.at(m.t0_s()).tau_ctrl_B;
  for (double t = m.t0_s() + 1.0; t <= m.tf_s(); t += 1.0) {
    const Vec3 tau = m.at(t).tau_ctrl_B;
    for (int i = 0; i < 3; ++i) changes += (tau(i) > 0.0) != (prev(i) > 0.0);
    prev = tau;
  }
  return changes;
}

}  // namespace

TEST(EigenaxisClosedLoop, PwmSimulatorFlyingTheYawFlipEndsOnTargetWithThePlannedPropellant) {
  const auto model = test::iss_model();
  const auto eph = test::beta0();
  const double noon = eph.next_orbit_noon(0.0);
  for (auto dir : {RotationDirection::kShortWay, RotationDirection::kLongWay}) {
    EigenaxisRequest req;
    req.q_B_L0 = test::plus_xvv();
    req.q_B_Lf = test::minus_xvv();
    req.t0_s = noon;
    req.duration_s = 93.0 * 60.0;
    req.direction = dir;
    const EigenaxisManeuver m(req, model, eph);
    const double predicted_kg = m.predicted_propellant_kg();

    spacecraft::ActuatorSimCore sim(model);
    const ReferencePoint r0 = m.at(m.t0_s());
    sim.reset(m.t0_s(), r0.q_B_I, r0.w_B);
    const spacecraft::OrbitSampler orbit_at = spacecraft::orbit_sampler(eph);
    const auto ticks = static_cast<int>(std::llround(req.duration_s / kDt));
    double max_error_rad = 0.0;
    spacecraft::ActuatorTick tick;
    for (int k = 0; k < ticks; ++k) {
      const double t = m.t0_s() + k * kDt;
      tick = sim.step(eph.at(t), orbit_at, to_command(m.at(t)), kDt);
      ASSERT_EQ(tick.mode, spacecraft::ActuatorMode::kTracking);
      max_error_rad = std::max(max_error_rad, tick.attitude_error_rad);
    }
    ASSERT_NEAR(tick.t_s, m.tf_s(), 1e-6);

    // Attitude: within the deadband box of the controller, far inside the 0.5° requirement.
    const Vec3 db = spacecraft::min_on_time_deadband_rad(sim.gains(), model.min_on_time_s, kDt);
    const double final_error_deg = math::rad_to_deg(math::attitude_error_rad(tick.q_B_L, test::minus_xvv()));
    EXPECT_LT(final_error_deg, 0.5);
    EXPECT_LT(max_error_rad, 1.25 * db.norm());

    // Propellant: momentum balance makes the PWM deliver the plan's impulse; what differs is
    //  (a) riding the deadband instead of the reference (bound above), and
    //  (b) quantisation where a torque changes sign: at most one minimum pulse against the new sign and one
    //      extra with it, per sign change, F t_min / (Isp g0) each.
    const double used_kg = tick.propellant_used_kg;
    const double quantum_kg = model.firing_mass_flow_kg_per_s() * model.min_on_time_s;
    const double tolerance_kg = deadband_riding_bound_kg(m, model, eph, db) + 2.0 * torque_sign_changes(m) * quantum_kg;
    EXPECT_NEAR(used_kg, predicted_kg, tolerance_kg);
    EXPECT_NEAR(used_kg / predicted_kg, 1.0, 0.05);  // the 5 % budget; the model bound is far tighter
    std::printf("[ measured ] %s: predicted %.4f kg, closed loop %.4f kg (%+.2f %%, model tolerance ±%.3f kg), "
                "final error %.3f deg, max tracking error %.3f deg\n",
                dir == RotationDirection::kShortWay ? "short way" : "long way", predicted_kg, used_kg,
                100.0 * (used_kg / predicted_kg - 1.0), tolerance_kg, final_error_deg, math::rad_to_deg(max_error_rad));
  }
}
