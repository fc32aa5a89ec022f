#include "planning/optimal/initial_guess.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "planning/eigenaxis.hpp"
#include "planning/optimal/optimal_plan.hpp"
#include "spacecraft/orbit_sampler.hpp"

namespace gnc::planning::optimal {

using math::Quat;
using math::Vec3;

namespace {

// Point j's OPM variables: q_B_I, w_B scaled by the reference rate, and the normalised torque u split into
// u⁺ = max(u, 0), u⁻ = max(−u, 0), each clipped to [0, 1].
void set_point(const Transcription& tr, std::vector<double>& x, int j, const Quat& q, const Vec3& w, const Vec3& u) {
  const double vals[4] = {q.w(), q.x(), q.y(), q.z()};
  for (int i = 0; i < 4; ++i) x[static_cast<std::size_t>(tr.var(j, kQ + i))] = vals[i];
  for (int i = 0; i < 3; ++i) {
    x[static_cast<std::size_t>(tr.var(j, kW + i))] = w(i) / tr.w_ref_rad_per_s();
    x[static_cast<std::size_t>(tr.var(j, kUp + i))] = std::clamp(u(i), 0.0, 1.0);
    x[static_cast<std::size_t>(tr.var(j, kUm + i))] = std::clamp(-u(i), 0.0, 1.0);
  }
}

void integrate_sun_state(const Transcription& tc, std::vector<double>& x) {
  const double c = tc.h() * tc.sun_integral_gain();
  const auto rho = [&](int j) { return x[static_cast<std::size_t>(tc.var(j, kRho))]; };
  for (int k = 0; k < tc.segments(); ++k) {
    const int a = 2 * k;
    const double Sa = x[static_cast<std::size_t>(tc.var(a, kS))];
    x[static_cast<std::size_t>(tc.var(a + 1, kS))] = Sa + c * (5 * rho(a) + 8 * rho(a + 1) - rho(a + 2)) / 24.0;
    x[static_cast<std::size_t>(tc.var(a + 2, kS))] = Sa + c * (rho(a) + 4 * rho(a + 1) + rho(a + 2)) / 6.0;
  }
}

void set_sun_rate(const Transcription& tc, std::vector<double>& x, int j) {
  Eigen::Matrix<double, 7, 1> qw;
  for (int i = 0; i < 7; ++i) qw(i) = x[static_cast<std::size_t>(tc.var(j, i))];
  const double sun_rate_sq = tc.point_function<double>(j, qw)(kOutSunRate);
  x[static_cast<std::size_t>(tc.var(j, kRho))] = 0.999 * std::sqrt(std::max(0.0, sun_rate_sq));
}

}  // namespace

std::vector<NamedStart> standard_starts(const Transcription& tr, const ephem::EphemerisModel& ephemeris) {
  const PlanRequest& rq = tr.request();
  std::vector<NamedStart> out;
  const bool same = math::attitude_error_rad(rq.q_B_L0, rq.q_B_Lf) < 1e-9;
  for (const bool long_way : {false, true}) {
    if (long_way && same) continue;
    EigenaxisRequest er;
    er.q_B_L0 = rq.q_B_L0;
    er.q_B_Lf = rq.q_B_Lf;
    er.t0_s = tr.t0_s();
    er.duration_s = tr.duration_s();
    er.direction = long_way ? RotationDirection::kLongWay : RotationDirection::kShortWay;
    auto eig = std::make_shared<EigenaxisManeuver>(er, tr.model(), ephemeris);
    const std::string base = long_way ? "eigenaxis-long" : "eigenaxis-short";
    out.push_back({base, long_way, [eig](double t) { return eig->at(t).q_B_L; }});
    const double A = math::deg_to_rad(rq.solver.perturbation_deg);
    const double t0 = tr.t0_s(), T = tr.duration_s();
    for (int p = 0; p < rq.solver.perturbed_starts_per_direction; ++p) {
      const bool roll = p % 2 == 0;
      const double sign = (p / 2) % 2 == 0 ? 1.0 : -1.0;
      const Vec3 axis = roll ? Vec3::UnitX() : Vec3::UnitY();
      const double amp = sign * A;
      char name[64];
      std::snprintf(name, sizeof name, "%s%s%+.0f", base.c_str(), roll ? "+roll" : "+pitch", math::rad_to_deg(amp));
      out.push_back({name, long_way, [eig, axis, amp, t0, T](double t) {
                       const double s = std::clamp((t - t0) / T, 0.0, 1.0);
                       return Quat(Eigen::AngleAxisd(amp * std::sin(math::kPi * s), axis)) * eig->at(t).q_B_L;
                     }});
    }
  }
  return out;
}

std::vector<double> guess_from_path(const Transcription& tr, const ephem::EphemerisModel& ephemeris,
                                    const AttitudePath& path) {
  const int P = tr.points();
  std::vector<double> x(static_cast<std::size_t>(tr.n_vars()), 0.0);
  const auto q_B_I_at = [&](double t) { return path(t).normalized() * spacecraft::lvlh_motion(ephemeris, t).q_L_I; };
  // w_B from dq/dt = −½ (0, w) ⊗ q  →  (0, w) = −2 q̇ ⊗ q⁻¹.
  const auto rate_at = [&](double t) {
    const double d = 0.5;
    const Quat qa = q_B_I_at(t - d), q = q_B_I_at(t);
    Quat qb = q_B_I_at(t + d);
    Quat qa2 = qa;
    if (qa2.dot(q) < 0) qa2.coeffs() *= -1.0;
    if (qb.dot(q) < 0) qb.coeffs() *= -1.0;
    Quat dq;
    dq.coeffs() = (qb.coeffs() - qa2.coeffs()) / (2.0 * d);
    const Quat w = dq * q.conjugate();
    return Vec3(-2.0 * w.vec());
  };
  Quat prev = tr.q0_B_I();
  for (int j = 0; j < P; ++j) {
    const double t = tr.time_s(j);
    Quat q = j == 0 ? tr.q0_B_I() : q_B_I_at(t);
    if (q.dot(prev) < 0) q.coeffs() *= -1.0;
    prev = q;
    Vec3 w = rate_at(t);
    if (j == 0) w = tr.w0_B();
    if (j == P - 1) w = tr.wf_B();
    const double d = 0.5;
    const Vec3 wdot = (rate_at(t + d) - rate_at(t - d)) / (2.0 * d);
    const ephem::OrbitState o = ephemeris.orbit().state(t);
    const Vec3 tau = spacecraft::inverse_dynamics_torque_B(tr.model(), q, w, wdot, {o.r_I, o.v_I});
    const Vec3 u = tau.cwiseQuotient(tr.torque_bound_nm());
    set_point(tr, x, j, q, w, u);
  }
  return x;
}

std::vector<double> lift_to_tcopm(const Transcription& opm, const std::vector<double>& x_opm, const Transcription& tc) {
  std::vector<double> x(static_cast<std::size_t>(tc.n_vars()), 0.0);
  const int P = tc.points();
  for (int j = 0; j < P; ++j) {
    for (int i = 0; i < kOpmVarsPerPoint; ++i)
      x[static_cast<std::size_t>(tc.var(j, i))] = x_opm[static_cast<std::size_t>(opm.var(j, i))];
    set_sun_rate(tc, x, j);
  }
  integrate_sun_state(tc, x);
  return x;
}

std::vector<double> guess_from_plan(const Transcription& tr, const OptimalPlan& plan) {
  std::vector<double> x(static_cast<std::size_t>(tr.n_vars()), 0.0);
  Quat prev = tr.q0_B_I();
  for (int j = 0; j < tr.points(); ++j) {
    const double t = tr.time_s(j);
    const ReferencePoint r = plan.at(t);
    Quat q = j == 0 ? tr.q0_B_I() : r.q_B_I;
    if (q.dot(prev) < 0) q.coeffs() *= -1.0;
    prev = q;
    const Vec3 w = j == 0 ? tr.w0_B() : (j == tr.points() - 1 ? tr.wf_B() : r.w_B);
    const Vec3 u = plan.control_torque_B(t).cwiseQuotient(tr.torque_bound_nm());
    set_point(tr, x, j, q, w, u);
    if (tr.thermal()) set_sun_rate(tr, x, j);
  }
  if (tr.thermal()) integrate_sun_state(tr, x);
  return x;
}

double min_window_angle_rad(const AttitudeNlp& nlp, const std::vector<SunlitWindow>& windows, const double* x) {
  double best = std::numeric_limits<double>::infinity();
  for (const SunlitWindow& w : windows) {
    double v = 0.0;
    for (const auto& [col, cf] : nlp.sun_integral_coefficients(w.t_end_s)) v += cf * x[col];
    for (const auto& [col, cf] : nlp.sun_integral_coefficients(w.t_start_s)) v -= cf * x[col];
    best = std::min(best, v);
  }
  return best;
}

}  // namespace gnc::planning::optimal
