#pragma once
// Where the sun is as a function of simulation time: either from the almanac at epoch + t (Γ advancing with
// the date), or a fixed direction (the synthetic beta geometry of docs/design.md §7).
#include "ephemeris/geometry.hpp"

namespace gnc::ephem {

class SunModel {
 public:
  static SunModel from_epoch(double epoch_jd_utc);
  static SunModel fixed_direction(const Vec3& sun_unit_I);  // throws std::invalid_argument on zero/non-finite

  Vec3 sun_unit_I(double t_s) const;
  bool is_fixed() const { return fixed_; }
  double epoch_jd_utc() const { return epoch_jd_; }
  // Γ at t (almanac model); for a fixed sun, the longitude that eq. 1 would need (may not exist exactly).
  double gamma_rad(double t_s) const;

 private:
  bool fixed_ = true;
  double epoch_jd_ = 2451545.0;
  Vec3 fixed_dir_ = Vec3::UnitX();
};

}  // namespace gnc::ephem
