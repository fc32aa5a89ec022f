#include "rendezvous/solve.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace gnc::rendezvous {

namespace {
constexpr std::array<Axis, 3> kAxes{Axis::tangential, Axis::radial, Axis::lateral};

void validate_points(const std::vector<ApplicationPoint>& points, int rows) {
  if (points.empty()) throw std::invalid_argument("no application points given");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto what = "application point " + std::to_string(i + 1);
    validate_psi(points[i].psi_rad, what);
    if (points[i].components.count() == 0) throw std::invalid_argument(what + " has no components");
    if (points[i].components.lateral && rows == kCoplanarRows) {
      throw std::invalid_argument(what + " has a lateral (W) component but B has only the 4 in-plane rows");
    }
  }
}
}  // namespace

const char* to_string(SolveKind kind) {
  switch (kind) {
    case SolveKind::exact: return "exact";
    case SolveKind::least_squares: return "least_squares";
    case SolveKind::minimum_norm: return "minimum_norm";
  }
  return "exact";
}

Eigen::MatrixXd influence_matrix(const LinearModel& model, const std::vector<ApplicationPoint>& points, int rows) {
  validate_points(points, rows);
  int unknowns = 0;
  for (const auto& p : points) unknowns += p.components.count();
  Eigen::MatrixXd a(rows, unknowns);
  int col = 0;
  for (const auto& p : points) {
    for (Axis axis : kAxes) {
      if (p.components.has(axis)) a.col(col++) = model.influence(axis, p.psi_rad).head(rows);
    }
  }
  return a;
}

Strategy strategy_from_unknowns(const std::vector<ApplicationPoint>& points, const Eigen::VectorXd& x) {
  Strategy s;
  Eigen::Index k = 0;
  for (const auto& p : points) {
    Maneuver m;
    m.psi_rad = p.psi_rad;
    for (Axis axis : kAxes) {
      if (!p.components.has(axis)) continue;
      if (k >= x.size()) throw std::invalid_argument("unknowns vector shorter than the point layout");
      const double v = x[k++];
      if (axis == Axis::tangential) m.t_mps = v;
      if (axis == Axis::radial) m.n_mps = v;
      if (axis == Axis::lateral) m.w_mps = v;
    }
    s.maneuvers.push_back(m);
  }
  if (k != x.size()) throw std::invalid_argument("unknowns vector longer than the point layout");
  return normalized(std::move(s));
}

Solution solve_strategy(const LinearModel& model, const std::vector<ApplicationPoint>& points,
                        const DeviationVector& b) {
  validate_deviation(b);
  const int rows = int(b.size());
  const Eigen::MatrixXd a = influence_matrix(model, points, rows);
  Solution sol;
  sol.unknowns = int(a.cols());
  sol.equations = rows;
  Eigen::VectorXd x;
  if (a.cols() == a.rows()) {
    sol.kind = SolveKind::exact;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
    // Column scales differ (the phase row grows as 3ψ); judge singularity on the column-normalised matrix.
    Eigen::MatrixXd scaled = a;
    for (Eigen::Index j = 0; j < scaled.cols(); ++j) scaled.col(j) /= scaled.col(j).norm();
    Eigen::FullPivLU<Eigen::MatrixXd> lu_scaled(scaled);
    lu_scaled.setThreshold(1e-11);
    if (!lu_scaled.isInvertible()) {
      throw std::invalid_argument(
          "the application points give a singular system (coinciding points or a degenerate layout)");
    }
    x = lu.solve(b);
  } else {
    sol.kind = a.cols() < a.rows() ? SolveKind::least_squares : SolveKind::minimum_norm;
    x = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(a).solve(b);
  }
  sol.strategy = strategy_from_unknowns(points, x);
  sol.residual = model.residual(sol.strategy, b);
  return sol;
}

}  // namespace gnc::rendezvous
