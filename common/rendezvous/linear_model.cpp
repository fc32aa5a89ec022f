#include "rendezvous/linear_model.hpp"

#include <cmath>
#include <stdexcept>

namespace gnc::rendezvous {

LinearModel::LinearModel(double kappa) : kappa_(kappa) {
  if (!std::isfinite(kappa) || std::abs(kappa) >= 0.1) {
    throw std::invalid_argument("kappa must be finite with |kappa| < 0.1");
  }
}

InfluenceColumn LinearModel::influence(Axis axis, double psi_rad) const {
  validate_psi(psi_rad, "influence column");
  const double theta = psi_rad * (1.0 - kappa_);
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  InfluenceColumn col = InfluenceColumn::Zero();
  switch (axis) {
    case Axis::tangential:
      col << 2.0 * (1.0 - c), 2.0 * s, 2.0 * c - 1.0, 4.0 * s - 3.0 * psi_rad, 0.0, 0.0;
      break;
    case Axis::radial:
      col << s, c, -s, -2.0 * (1.0 - c), 0.0, 0.0;
      break;
    case Axis::lateral:
      col << 0.0, 0.0, 0.0, 0.0, std::sin(psi_rad), std::cos(psi_rad);
      break;
  }
  return col;
}

Eigen::VectorXd LinearModel::produced_deviation(const Strategy& strategy, int rows) const {
  if (rows != kCoplanarRows && rows != kAllRows) throw std::invalid_argument("rows must be 4 or 6");
  validate_strategy(strategy);
  InfluenceColumn sum = InfluenceColumn::Zero();
  for (const auto& m : strategy.maneuvers) {
    sum += m.t_mps * influence(Axis::tangential, m.psi_rad) + m.n_mps * influence(Axis::radial, m.psi_rad) +
           m.w_mps * influence(Axis::lateral, m.psi_rad);
  }
  return sum.head(rows);
}

EquationResidual LinearModel::residual(const Strategy& strategy, const DeviationVector& b) const {
  validate_deviation(b);
  EquationResidual r;
  r.rows_mps = produced_deviation(strategy, int(b.size())) - b;
  r.max_abs_mps = r.rows_mps.cwiseAbs().maxCoeff();
  const double scale = b.norm();
  r.relative = scale > 0.0 ? r.rows_mps.norm() / scale : r.rows_mps.norm();
  return r;
}

DeviationVector LinearModel::free_drift_deviation(const DeviationVector& b, double psi_rad) const {
  validate_deviation(b);
  validate_psi(psi_rad, "free drift");
  const double a = b[0] + b[2];
  const double ex = b[0] + 2.0 * b[2];
  const double ey = b[1];
  const double l = b[3] - 2.0 * b[1];
  const double theta = psi_rad * (1.0 - kappa_);
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  DeviationVector out(b.size());
  out[0] = 2.0 * a - (ex * c + ey * s);
  out[1] = ey * c - ex * s;
  out[2] = ex * c + ey * s - a;
  out[3] = 2.0 * out[1] + l + 3.0 * a * psi_rad;
  if (b.size() == kAllRows) {
    const double zy = b[4];
    const double zx = b[5];
    out[4] = zy * std::cos(psi_rad) - zx * std::sin(psi_rad);
    out[5] = zx * std::cos(psi_rad) + zy * std::sin(psi_rad);
  }
  return out;
}

}  // namespace gnc::rendezvous
