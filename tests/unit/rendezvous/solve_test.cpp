// Solving strategies for given points: exact, least squares, minimum norm; always with the residual.
#include <gtest/gtest.h>

#include <cmath>

#include "rendezvous/solve.hpp"

namespace gnc::rendezvous {
namespace {

const Components kT{true, false, false};
const Components kTN{true, true, false};
const Components kTW{true, false, true};

TEST(rendezvous_Solve, SquareCoplanarSystemSatisfiesTheEquations) {
  const DeviationVector b = (DeviationVector(4) << -50.792, -208.262, 192.973, -119708.0).finished();
  for (double kappa : {0.0, 6.0e-4}) {
    const LinearModel model(kappa);
    const auto sol = solve_strategy(model, {{288.58, kT}, {285.18, kT}, {2.43, kT}, {0.16, kT}}, b);
    EXPECT_EQ(sol.kind, SolveKind::exact);
    EXPECT_LE(sol.residual.relative, 1e-9);
    // Independent check of the residual from the model's forward map.
    EXPECT_LE((model.produced_deviation(sol.strategy, 4) - b).norm() / b.norm(), 1e-9);
    double sum_t = 0.0;
    for (const auto& m : sol.strategy.maneuvers) sum_t += m.t_mps;
    EXPECT_NEAR(sum_t, b[0] + b[2], 1e-9 * b.norm());  // B₁ + B₃ = ΣT
    EXPECT_GT(sol.strategy.maneuvers.front().psi_rad, sol.strategy.maneuvers.back().psi_rad);
  }
}

TEST(rendezvous_Solve, SquareNonCoplanarAndRadialLayouts) {
  const DeviationVector b = (DeviationVector(6) << 107.91, -96.138, 56.219, -139027.5, -0.529, -4.997).finished();
  const LinearModel model(5.9e-4);
  const auto sol = solve_strategy(model, {{288.91, kTW}, {286.40, kTW}, {5.89, kT}, {0.16, kT}}, b);
  EXPECT_EQ(sol.kind, SolveKind::exact);
  EXPECT_LE(sol.residual.relative, 1e-9);
  const DeviationVector b4 = b.head(4);
  const auto tn = solve_strategy(model, {{288.91, kTN}, {5.89, kTN}}, b4);
  EXPECT_LE(tn.residual.relative, 1e-9);
  EXPECT_NE(tn.strategy.maneuvers.front().n_mps, 0.0);
}

TEST(rendezvous_Solve, OverDeterminedIsLeastSquaresUnderDeterminedIsMinimumNorm) {
  const LinearModel model(0.0);
  // Consistent B from a known 3-impulse strategy, solved with those 3 points: least squares recovers it.
  Strategy truth{{{200.0, 10.0, 0.0, 0.0}, {100.0, -4.0, 0.0, 0.0}, {3.0, 2.5, 0.0, 0.0}}};
  const DeviationVector b = model.produced_deviation(truth, 4);
  const auto ls = solve_strategy(model, {{200.0, kT}, {100.0, kT}, {3.0, kT}}, b);
  EXPECT_EQ(ls.kind, SolveKind::least_squares);
  EXPECT_LE(ls.residual.relative, 1e-9);
  EXPECT_NEAR(ls.strategy.maneuvers[1].t_mps, -4.0, 1e-8);
  // Inconsistent B: a non-zero residual is reported, and it is the least-squares one (orthogonal to A).
  DeviationVector b_bad = b;
  b_bad[1] += 5.0;
  const auto ls_bad = solve_strategy(model, {{200.0, kT}, {100.0, kT}, {3.0, kT}}, b_bad);
  EXPECT_GT(ls_bad.residual.max_abs_mps, 0.1);
  const Eigen::MatrixXd a = influence_matrix(model, {{200.0, kT}, {100.0, kT}, {3.0, kT}}, 4);
  EXPECT_LT((a.transpose() * ls_bad.residual.rows_mps).norm(), 1e-10 * a.norm() * b_bad.norm());
  // Five unknowns for four rows: the minimum-norm solution, exact.
  const auto mn = solve_strategy(model, {{200.0, kT}, {150.0, kT}, {100.0, kT}, {50.0, kT}, {3.0, kT}}, b);
  EXPECT_EQ(mn.kind, SolveKind::minimum_norm);
  EXPECT_LE(mn.residual.relative, 1e-9);
}

TEST(rendezvous_Solve, RejectsBadInputsWithClearErrors) {
  const LinearModel model(0.0);
  const DeviationVector b4 = DeviationVector::Ones(4);
  EXPECT_THROW(solve_strategy(model, {}, b4), std::invalid_argument);
  EXPECT_THROW(solve_strategy(model, {{-1.0, kT}, {2.0, kT}, {3.0, kT}, {4.0, kT}}, b4), std::invalid_argument);
  EXPECT_THROW(solve_strategy(model, {{1.0, kTW}, {2.0, kT}, {3.0, kT}}, b4), std::invalid_argument);
  EXPECT_THROW(solve_strategy(model, {{1.0, kT}, {1.0, kT}, {3.0, kT}, {4.0, kT}}, b4), std::invalid_argument);
  EXPECT_THROW(solve_strategy(model, {{1.0, Components{false, false, false}}}, b4), std::invalid_argument);
  EXPECT_THROW(solve_strategy(model, {{1.0, kT}}, DeviationVector::Ones(3)), std::invalid_argument);
  try {
    solve_strategy(model, {{1.0, kT}, {1.0, kT}, {3.0, kT}, {4.0, kT}}, b4);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos);
  }
}

TEST(rendezvous_Components, ParseAndPrint) {
  EXPECT_EQ(parse_components("tw"), kTW);
  EXPECT_EQ(to_string(parse_components("WNT")), "TNW");
  EXPECT_THROW(parse_components(""), std::invalid_argument);
  EXPECT_THROW(parse_components("TX"), std::invalid_argument);
  EXPECT_THROW(parse_components("TT"), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::rendezvous
