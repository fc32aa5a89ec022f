#pragma once
// Accelerate–coast–decelerate angle profile for a rotation of `angle_rad` in `duration_s` (docs/design.md §8):
// constant angular acceleration over the first fraction of the duration, constant rate, constant deceleration
// over the last fraction. The rate is continuous (a trapezoid, zero at both ends); the acceleration steps.
namespace gnc::planning {

struct AccelCoastDecelFractions {
  double accelerate = 0.1;  // of the duration
  double decelerate = 0.1;
};

struct ProfilePoint {
  double angle_rad = 0.0;
  double rate_rad_per_s = 0.0;
  double accel_rad_per_s2 = 0.0;
};

class AccelCoastDecelProfile {
 public:
  // Throws std::invalid_argument for a negative or non-finite angle, a non-positive duration, or fractions
  // outside (0, 1] whose sum exceeds 1.
  AccelCoastDecelProfile(double angle_rad, double duration_s, AccelCoastDecelFractions fractions = {});

  // At time `since_start_s` from the start; before 0 the start, from the duration on the end (at rest).
  // Right-continuous: at a phase boundary the acceleration of the phase that begins there.
  ProfilePoint at(double since_start_s) const;

  double angle_rad() const { return angle_rad_; }
  double duration_s() const { return duration_s_; }
  double accelerate_end_s() const { return t_accel_s_; }
  double decelerate_start_s() const { return duration_s_ - t_decel_s_; }
  double coast_rate_rad_per_s() const { return coast_rate_; }

 private:
  double angle_rad_, duration_s_, t_accel_s_, t_decel_s_, coast_rate_;
};

}  // namespace gnc::planning
