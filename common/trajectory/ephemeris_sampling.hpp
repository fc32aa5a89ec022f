#pragma once
// Sampling an attitude history over an ephemeris: the time grid every planner and profile uses, and the
// orbit/Sun columns of each row taken from the ephemeris snapshot at the row's time (docs/design.md §12 CSV contract).
#include <functional>

#include "ephemeris/ephemeris_model.hpp"
#include "trajectory/sample.hpp"

namespace gnc::trajectory {

// The attitude columns of one row: q_B_I, body rate w_B (rad/s, relative to ECI) and control torque (N·m).
struct AttitudeColumns {
  math::Quat q_B_I = math::Quat::Identity();
  math::Vec3 w_B = math::Vec3::Zero();
  math::Vec3 tau_B = math::Vec3::Zero();
};

// The attitude at t; the snapshot is the ephemeris at t (for attitudes given relative to LVLH).
using AttitudeAt = std::function<AttitudeColumns(double t_s, const ephem::EphemerisSnapshot& e)>;

// Rows at t0, t0 + dt, …, with tf always the last (the last step shortened when tf − t0 is not a multiple of
// dt): t_s, r_I, v_I, sun_I and sunlit from ephemeris.at(t), the rest from attitude(t, snapshot).
// Throws std::invalid_argument unless dt is positive and finite and t0 ≤ tf are finite.
Trajectory sample_over_ephemeris(const ephem::EphemerisModel& ephemeris, double t0_s, double tf_s, double dt_s,
                                 const AttitudeAt& attitude);

}  // namespace gnc::trajectory
