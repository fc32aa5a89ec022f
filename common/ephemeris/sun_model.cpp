#include "ephemeris/sun_model.hpp"

#include <cmath>
#include <stdexcept>

#include "ephemeris/almanac.hpp"

namespace gnc::ephem {

SunModel SunModel::from_epoch(double epoch_jd_utc) {
  if (!std::isfinite(epoch_jd_utc)) throw std::invalid_argument("sun model epoch must be finite");
  SunModel m;
  m.fixed_ = false;
  m.epoch_jd_ = epoch_jd_utc;
  return m;
}

SunModel SunModel::fixed_direction(const Vec3& sun_unit_I) {
  if (!sun_unit_I.allFinite() || !(sun_unit_I.norm() > 0.0))
    throw std::invalid_argument("fixed sun direction must be a finite non-zero vector");
  SunModel m;
  m.fixed_ = true;
  m.fixed_dir_ = sun_unit_I.normalized();
  return m;
}

Vec3 SunModel::sun_unit_I(double t_s) const {
  if (fixed_) return fixed_dir_;
  return sun_unit_eci(gamma_rad(t_s));
}

double SunModel::gamma_rad(double t_s) const {
  if (fixed_) return std::atan2(fixed_dir_.y(), fixed_dir_.x());
  return solar_longitude_rad(epoch_jd_ + t_s / math::kSecondsPerDay);
}

}  // namespace gnc::ephem
