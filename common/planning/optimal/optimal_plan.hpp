#pragma once
// A solved OPM/TCOPM as a streamable plan: the transcription's Hermite–Simpson interpolants evaluated at any t.
// States (q_B_I, w_B) are the cubic Hermite through the node values and node derivatives f (which passes
// through the midpoint by the interpolation defect); its derivative gives ẇ_B; the control torque is the
// quadratic through the node and midpoint controls (at every collocation point it equals the inverse
// dynamics of the interpolated state exactly). Outside [t0, tf] the end attitudes are held in LVLH.
#include <memory>
#include <vector>

#include "planning/optimal/transcription.hpp"
#include "planning/reference_point.hpp"
#include "trajectory/sample.hpp"

namespace gnc::planning::optimal {

class OptimalPlan {
 public:
  OptimalPlan(std::shared_ptr<const Transcription> transcription, std::vector<double> x,
              const ephem::EphemerisModel& ephemeris);

  ReferencePoint at(double t_s) const;
  // Samples [t0, tf] every dt_s, the end included (docs/design.md §12 CSV rows; tau_B = planned control torque).
  trajectory::Trajectory sample(double dt_s) const;

  double t0_s() const { return tr_->t0_s(); }
  double tf_s() const { return tr_->tf_s(); }
  // ∫ Σ_i |τ_i| / (L_i Isp g0) dt of the planned controls (Simpson on the collocation points).
  double propellant_kg() const;
  // The planned control torque (quadratic interpolant) — the open-loop input of a re-integration.
  math::Vec3 control_torque_B(double t_s) const;
  // Sun-rate integral state at t (TCOPM), rad; 0 for OPM plans.
  double sun_integral_rad(double t_s) const;

  const Transcription& transcription() const { return *tr_; }
  std::shared_ptr<const Transcription> transcription_ptr() const { return tr_; }
  const std::vector<double>& variables() const { return x_; }
  const ephem::EphemerisModel& ephemeris() const { return ephemeris_; }

 private:
  struct Local {
    int k = 0;
    double s = 0.0;
  };
  Local locate(double t_s) const;
  ReferencePoint hold(double t_s, const math::Quat& q_B_L) const;

  std::shared_ptr<const Transcription> tr_;
  std::vector<double> x_;
  std::vector<Eigen::VectorXd> f_;  // scaled state derivative per point
  ephem::EphemerisModel ephemeris_;
};

// A plan solved elsewhere (a checkpoint, rank 0 of an MPI job) rebuilt from its solution vector on the grid
// `request` defines — the OPM grid when `thermal` is false, since a TCOPM that converged to its OPM is saved as one.
// Throws std::invalid_argument naming both variable counts when `x` does not fit that grid.
std::shared_ptr<const OptimalPlan> rebuild_plan(PlanRequest request, bool thermal, std::vector<double> x,
                                                const spacecraft::SpacecraftModel& model,
                                                const ephem::EphemerisModel& ephemeris);

}  // namespace gnc::planning::optimal
