#pragma once
// The nonlinear flight under both validations (propagate.hpp): the station and the chaser integrated together with
// two-body (+ J2) gravity from the start to rendezvous, the chaser receiving impulses or flying thrust arcs in its
// local frame. Internal to gnc_rendezvous.
#include <Eigen/Dense>

#include <vector>

#include "rendezvous/propagate.hpp"
#include "rendezvous/vehicle.hpp"

namespace gnc::rendezvous::detail {

struct LocalFrame {
  Eigen::Vector3d radial;
  Eigen::Vector3d transversal;
  Eigen::Vector3d normal;

  // T, N, W components to ECI.
  Eigen::Vector3d to_inertial(const Eigen::Vector3d& tnw) const {
    return tnw.x() * transversal + tnw.y() * radial + tnw.z() * normal;
  }
};
LocalFrame local_frame(const OrbitalState& s);

// Two-body (+ J2) gravitational acceleration at ECI position r.
Eigen::Vector3d gravity(const Eigen::Vector3d& r_m, const EarthModel& earth, bool j2);

class Flight {
 public:
  // Both bodies at time-to-go `psi_start_rad`: the station on its orbit, the chaser from the free drift of B.
  Flight(const ReferenceOrbit& orbit, double u_rdv_rad, const DeviationVector& b, const LinearModel& model,
         const PropagationOptions& options, double psi_start_rad);

  // Time relative to rendezvous (≤ 0) of a time-to-go, from the station's unwrapped argument of latitude.
  double time_of(double psi_rad) const;
  // Its inverse: the time-to-go of a time relative to rendezvous.
  double psi_of(double t_s) const;
  double now_s() const { return t_s_; }
  double min_radius_m() const { return min_radius_m_; }

  // The station-minus-chaser deviation now, in B's units and rows (`rows` 4 or 6): the inverse of the placement at
  // the start (radial offset from the radii, along-track from the angle between the radius vectors, velocities each
  // in its own local frame).
  DeviationVector deviation(int rows) const;

  void coast_to(double t_s);
  void impulse(const Eigen::Vector3d& dv_tnw_mps);
  // Thrust F along the unit `direction_tnw` (held in the local frame) for `duration_s`; `mass_kg` falls at F / c.
  // Returns ∫ F / m dt, integrated along the arc.
  double burn(const Eigen::Vector3d& direction_tnw, double duration_s, const Vehicle& vehicle, double& mass_kg);
  // Coast to rendezvous and measure the miss.
  PropagationResult arrive();

 private:
  void step_pair(double h_s);

  const ReferenceOrbit& orbit_;
  PropagationOptions options_;
  std::vector<double> psi_table_, t_table_;
  OrbitalState station_, chaser_;
  double t_s_ = 0.0;
  double min_radius_m_ = 0.0;
  PropagationResult start_;
};

}  // namespace gnc::rendezvous::detail
