#include "planning/optimal/optimal_plan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "spacecraft/orbit_sampler.hpp"
#include "trajectory/ephemeris_sampling.hpp"

namespace gnc::planning::optimal {

using math::Quat;
using math::Vec3;

OptimalPlan::OptimalPlan(std::shared_ptr<const Transcription> tr, std::vector<double> x,
                         const ephem::EphemerisModel& ephemeris)
    : tr_(std::move(tr)), x_(std::move(x)), ephemeris_(ephemeris) {
  if (static_cast<int>(x_.size()) != tr_->n_vars()) throw std::invalid_argument("optimal plan: variable count mismatch");
  f_.reserve(static_cast<std::size_t>(tr_->points()));
  for (int j = 0; j < tr_->points(); ++j) f_.push_back(tr_->state_derivative(j, x_.data() + tr_->var(j, 0)));
}

std::shared_ptr<const OptimalPlan> rebuild_plan(PlanRequest request, bool thermal, std::vector<double> x,
                                                const spacecraft::SpacecraftModel& model,
                                                const ephem::EphemerisModel& ephemeris) {
  if (!thermal) request.algorithm = Algorithm::kOpm;
  const auto tr = std::make_shared<const Transcription>(request, model, ephemeris);
  if (static_cast<int>(x.size()) != tr->n_vars())
    throw std::invalid_argument("the saved solution has " + std::to_string(x.size()) + " variables, this grid " +
                                std::to_string(tr->n_vars()));
  return std::make_shared<const OptimalPlan>(tr, std::move(x), ephemeris);
}

OptimalPlan::Local OptimalPlan::locate(double t_s) const {
  const int N = tr_->segments();
  const double tau = std::clamp((t_s - tr_->t0_s()) / tr_->duration_s(), 0.0, 1.0);
  const int k = std::min(N - 1, static_cast<int>(std::floor(tau * N)));
  return {k, tau * N - k};
}

ReferencePoint OptimalPlan::hold(double t_s, const Quat& q_B_L) const {
  const spacecraft::LvlhMotion l = spacecraft::lvlh_motion(ephemeris_, t_s);
  const ephem::OrbitState o = ephemeris_.orbit().state(t_s);
  ReferencePoint r;
  r.t_s = t_s;
  r.q_B_L = math::canonical(q_B_L.normalized());
  r.q_B_I = math::canonical(r.q_B_L * l.q_L_I);
  r.w_B = r.q_B_I * l.w_LI_I;
  r.wdot_B = r.q_B_I * l.wdot_LI_I;
  const spacecraft::OrbitSample at{o.r_I, o.v_I};
  r.tau_env_B = spacecraft::environment_torque_B(tr_->model(), r.q_B_I, at);
  r.tau_ctrl_B = spacecraft::inverse_dynamics_torque_B(tr_->model(), r.q_B_I, r.w_B, r.wdot_B, at);
  return r;
}

Vec3 OptimalPlan::control_torque_B(double t_s) const {
  if (t_s < tr_->t0_s() || t_s > tr_->tf_s()) return (t_s < tr_->t0_s() ? hold(t_s, tr_->request().q_B_L0)
                                                                           : hold(t_s, tr_->request().q_B_Lf)).tau_ctrl_B;
  const Local L = locate(t_s);
  const Eigen::Vector3d b = quadratic_basis(L.s);
  Vec3 du = Vec3::Zero();
  for (int a = 0; a < 3; ++a) {
    const int j = 2 * L.k + a;
    for (int i = 0; i < 3; ++i) du(i) += b(a) * (x_[tr_->var(j, kUp + i)] - x_[tr_->var(j, kUm + i)]);
  }
  return tr_->torque_bound_nm().cwiseProduct(du);
}

double OptimalPlan::sun_integral_rad(double t_s) const {
  if (!tr_->thermal()) return 0.0;
  const Local L = locate(t_s);
  const Eigen::Vector3d I = quadratic_basis_integral(L.s) * (tr_->h() * tr_->sun_integral_gain());
  double S = x_[tr_->var(2 * L.k, kS)];
  for (int a = 0; a < 3; ++a) S += I(a) * x_[tr_->var(2 * L.k + a, kRho)];
  return S;
}

ReferencePoint OptimalPlan::at(double t_s) const {
  if (t_s < tr_->t0_s()) return hold(t_s, tr_->request().q_B_L0);
  if (t_s > tr_->tf_s()) return hold(t_s, tr_->request().q_B_Lf);
  const Local L = locate(t_s);
  const double s = L.s, s2 = s * s, s3 = s2 * s, h = tr_->h();
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  const int a = 2 * L.k, b = a + 2;
  Eigen::Matrix<double, 7, 1> xa, xb;
  for (int i = 0; i < 7; ++i) {
    xa(i) = x_[tr_->var(a, i)];
    xb(i) = x_[tr_->var(b, i)];
  }
  const auto fa = f_[static_cast<std::size_t>(a)].head<7>(), fb = f_[static_cast<std::size_t>(b)].head<7>();
  const Eigen::Matrix<double, 7, 1> xs = h00 * xa + h10 * h * fa + h01 * xb + h11 * h * fb;
  const Eigen::Matrix<double, 7, 1> dxs = (d00 * xa + d10 * h * fa + d01 * xb + d11 * h * fb) / h;  // d/dτ
  const double wref = tr_->w_ref_rad_per_s(), T = tr_->duration_s();
  const spacecraft::LvlhMotion l = spacecraft::lvlh_motion(ephemeris_, t_s);
  const ephem::OrbitState o = ephemeris_.orbit().state(t_s);
  ReferencePoint r;
  r.t_s = t_s;
  r.q_B_I = math::canonical(Quat(xs(0), xs(1), xs(2), xs(3)).normalized());
  r.q_B_L = math::canonical(r.q_B_I * l.q_L_I.conjugate());
  r.w_B = wref * xs.tail<3>();
  r.wdot_B = (wref / T) * dxs.tail<3>();
  r.w_BL_B = r.w_B - r.q_B_I * l.w_LI_I;
  const spacecraft::OrbitSample at{o.r_I, o.v_I};
  r.tau_env_B = spacecraft::environment_torque_B(tr_->model(), r.q_B_I, at);
  r.tau_ctrl_B = control_torque_B(t_s);
  return r;
}

double OptimalPlan::propellant_kg() const {
  const int P = tr_->points();
  const double base = tr_->duration_s() / (6.0 * tr_->segments());
  const Vec3 w = tr_->model().propellant_per_torque_impulse_kg_per_nms().cwiseProduct(tr_->torque_bound_nm());
  double total = 0.0;
  for (int j = 0; j < P; ++j) {
    const double wj = base * ((j == 0 || j == P - 1) ? 1.0 : (j % 2 ? 4.0 : 2.0));
    for (int i = 0; i < 3; ++i) total += wj * w(i) * std::abs(x_[tr_->var(j, kUp + i)] - x_[tr_->var(j, kUm + i)]);
  }
  return total;
}

trajectory::Trajectory OptimalPlan::sample(double dt_s) const {
  if (!std::isfinite(dt_s) || !(dt_s > 0.0)) throw std::invalid_argument("optimal plan: sample step must be positive");
  return trajectory::sample_over_ephemeris(ephemeris_, t0_s(), tf_s(), dt_s, [this](double t, const auto&) {
    const ReferencePoint r = at(t);
    return trajectory::AttitudeColumns{r.q_B_I, r.w_B, r.tau_ctrl_B};
  });
}

}  // namespace gnc::planning::optimal
