#pragma once
// Forward-mode automatic differentiation types of the collocation (docs/design.md §8 "exact sparse first and second
// derivatives"): Eigen's unsupported AutoDiffScalar with fixed-size derivative vectors, nested once for the
// Hessian. Each collocation point's function has kPointInputs inputs (q_B_I, scaled w_B), so a point costs one
// first-order pass for its Jacobian and one nested pass for its Lagrangian Hessian block.
#pragma GCC system_header
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

namespace gnc::planning::optimal {

inline constexpr int kPointInputs = 7;
using Grad = Eigen::Matrix<double, kPointInputs, 1>;
using Ad1 = Eigen::AutoDiffScalar<Grad>;
using Ad1Vec = Eigen::Matrix<Ad1, kPointInputs, 1>;
using Ad2 = Eigen::AutoDiffScalar<Ad1Vec>;

}  // namespace gnc::planning::optimal
