#pragma once
// Fixed-size Eigen types templated on the scalar, so the dynamics can be evaluated in double (simulator,
// planners) and in Eigen::AutoDiffScalar (the OPM/TCOPM collocation, docs/design.md §8 "exact derivatives").
// Quaternions are plain 4-vectors (w, x, y, z) here: Eigen::Quaternion's SIMD paths assume float/double.
#include <Eigen/Dense>

namespace gnc::spacecraft {

template <class T> using Vec3T = Eigen::Matrix<T, 3, 1>;
template <class T> using Mat3T = Eigen::Matrix<T, 3, 3>;
template <class T> using QuatWxyzT = Eigen::Matrix<T, 4, 1>;
// Attitude state x = (q_B_I as w, x, y, z; w_B in rad/s): the layout of the collocation variables.
template <class T> using AttitudeStateVectorT = Eigen::Matrix<T, 7, 1>;

}  // namespace gnc::spacecraft
