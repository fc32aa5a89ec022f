#pragma once
// Quaternion and DCM helpers on Eigen (docs/design.md §4).
// Convention: q_B_I is the Hamilton quaternion whose Eigen rotation matrix R_B_I maps ECI components to
// body components, v_B = R_B_I v_I. Composition follows the matrices: q_B_I = q_B_L * q_L_I.
#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "math/units.hpp"

namespace gnc::math {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// Elementary frame (passive) rotations: the matrix that maps components in the old frame to components
// in a frame rotated by `angle_rad` about old axis x (1), y (2) or z (3).
Mat3 frame_rotation_x(double angle_rad);
Mat3 frame_rotation_y(double angle_rad);
Mat3 frame_rotation_z(double angle_rad);

// Quaternion of a DCM (R maps frame-A components to frame-B components → returns q_B_A), normalised and
// with a non-negative scalar part so that equal attitudes compare equal on the wire.
Quat quat_from_dcm(const Mat3& R_B_A);

// Canonical sign: w >= 0 (q and −q are the same attitude).
Quat canonical(const Quat& q);

// Smallest rotation angle between two attitudes, in [0, π].
double attitude_error_rad(const Quat& q_a, const Quat& q_b);

// Angle between two non-zero vectors, in [0, π]; atan2 form, accurate for small and near-π angles.
double angle_between_rad(const Vec3& a, const Vec3& b);

// Cross-product (skew) matrix: skew(a) b = a × b.
Mat3 skew(const Vec3& a);

// Time derivative of q_B_I for body rate w_B (body w.r.t. inertial, body components):
// since dR_B_I/dt = −[w_B×] R_B_I, dq_B_I/dt = −½ (0, w_B) ⊗ q_B_I.
Eigen::Vector4d quat_derivative_wxyz(const Quat& q_B_I, const Vec3& w_B);

// Exact propagation of q_B_I over dt_s under constant body rate w_B.
Quat propagate_constant_rate(const Quat& q_B_I, const Vec3& w_B, double dt_s);

// Axis-angle rotation (rotation vector) of the attitude change q_to * q_from^-1, i.e. the vector phi such
// that q_to = exp(phi) * q_from; |phi| <= π.
Vec3 rotation_vector(const Quat& q_from, const Quat& q_to);

// True when |‖q‖ − 1| <= tolerance and all components are finite.
bool is_unit_quaternion(double w, double x, double y, double z, double tolerance = 1e-6);

}  // namespace gnc::math
