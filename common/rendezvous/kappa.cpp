#include "rendezvous/kappa.hpp"

#include <cmath>
#include <stdexcept>

#include "rendezvous/linear_model.hpp"

namespace gnc::rendezvous {

KappaMode parse_kappa_mode(std::string_view text) {
  if (text == "zero") return KappaMode::zero;
  if (text == "j2" || text == "j2_theory") return KappaMode::j2_theory;
  if (text == "fitted") return KappaMode::fitted;
  throw std::invalid_argument("kappa must be \"zero\", \"j2\", \"fitted\" or a number, got \"" + std::string(text) +
                              "\"");
}

std::string to_string(KappaMode mode) {
  switch (mode) {
    case KappaMode::zero: return "zero";
    case KappaMode::j2_theory: return "j2";
    case KappaMode::fitted: return "fitted";
    case KappaMode::given: return "given";
  }
  return "zero";
}

namespace {

double squared_residual(const Strategy& reference, const DeviationVector& b, double kappa) {
  const LinearModel model(kappa);
  return (model.produced_deviation(reference, int(b.size())) - b).squaredNorm();
}

}  // namespace

KappaFit fit_kappa(const Strategy& reference, const DeviationVector& b, double half_width) {
  validate_deviation(b);
  validate_strategy(reference);
  if (reference.maneuvers.empty()) throw std::invalid_argument("fitting kappa needs a non-empty reference strategy");
  if (!std::isfinite(half_width) || half_width <= 0.0 || half_width >= 0.1) {
    throw std::invalid_argument("kappa search half-width must be within (0, 0.1)");
  }
  constexpr int kScan = 400;
  const double step = 2.0 * half_width / kScan;
  double best_kappa = -half_width;
  double best = squared_residual(reference, b, best_kappa);
  for (int i = 1; i <= kScan; ++i) {
    const double k = -half_width + step * i;
    const double v = squared_residual(reference, b, k);
    if (v < best) {
      best = v;
      best_kappa = k;
    }
  }
  // Golden-section refinement inside the bracketing scan cells.
  double lo = std::max(-half_width, best_kappa - step);
  double hi = std::min(half_width, best_kappa + step);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - g * (hi - lo);
  double x2 = lo + g * (hi - lo);
  double f1 = squared_residual(reference, b, x1);
  double f2 = squared_residual(reference, b, x2);
  for (int it = 0; it < 80 && hi - lo > 1e-14; ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = squared_residual(reference, b, x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = squared_residual(reference, b, x2);
    }
  }
  KappaFit fit;
  fit.kappa = 0.5 * (lo + hi);
  fit.residual = LinearModel(fit.kappa).residual(reference, b);
  return fit;
}

double select_kappa(KappaMode mode, const ReferenceOrbit& orbit, const Strategy* reference, const DeviationVector& b,
                    double given_value) {
  switch (mode) {
    case KappaMode::zero: return 0.0;
    case KappaMode::j2_theory: return kappa_j2_theory(orbit);
    case KappaMode::fitted:
      if (reference == nullptr || reference->maneuvers.empty()) {
        throw std::invalid_argument("kappa \"fitted\" needs a reference strategy");
      }
      return fit_kappa(*reference, b).kappa;
    case KappaMode::given:
      static_cast<void>(LinearModel(given_value));  // validates the value
      return given_value;
  }
  return 0.0;
}

}  // namespace gnc::rendezvous
