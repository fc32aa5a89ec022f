#include "bus/wire_math.hpp"

#include <cmath>

namespace gnc::bus {

gnc::Vector3 to_wire(const math::Vec3& v) {
  gnc::Vector3 out;
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
  return out;
}

math::Vec3 from_wire(const gnc::Vector3& v) { return {v.x(), v.y(), v.z()}; }

gnc::Quaternion to_wire(const math::Quat& q) {
  const math::Quat c = math::canonical(q);
  gnc::Quaternion out;
  out.w(c.w());
  out.x(c.x());
  out.y(c.y());
  out.z(c.z());
  return out;
}

math::Quat from_wire(const gnc::Quaternion& q) { return math::Quat(q.w(), q.x(), q.y(), q.z()); }

bool is_valid_unit(const gnc::Quaternion& q, double tolerance) {
  return math::is_unit_quaternion(q.w(), q.x(), q.y(), q.z(), tolerance);
}

bool is_finite(const gnc::Vector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace gnc::bus
