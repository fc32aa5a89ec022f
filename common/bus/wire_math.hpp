#pragma once
// IDL vectors and quaternions to and from the domain's math types: the part of the conversions (convert.hpp) that
// needs only the IDL types, no participant, so that an offline reader of recordings (common/recording) converts
// with the same code as the services.
#include "gnc_common.h"
#include "math/rotation.hpp"

namespace gnc::bus {

gnc::Vector3 to_wire(const math::Vec3& v);
math::Vec3 from_wire(const gnc::Vector3& v);
// Scalar first on the wire, canonical sign (w >= 0).
gnc::Quaternion to_wire(const math::Quat& q);
math::Quat from_wire(const gnc::Quaternion& q);
// True when every component is finite and the norm is 1 within tolerance.
bool is_valid_unit(const gnc::Quaternion& q, double tolerance = 1e-6);
bool is_finite(const gnc::Vector3& v);

}  // namespace gnc::bus
