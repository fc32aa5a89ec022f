#pragma once
// Choice of the J2 factor κ of the linear model (docs/design.md §10): 0 (Kuzmak's Keplerian model), the J2 theory
// value, a value fitted to a reference strategy, or a given value.
#include <string>
#include <string_view>

#include "rendezvous/case_types.hpp"
#include "rendezvous/reference_orbit.hpp"

namespace gnc::rendezvous {

enum class KappaMode { zero, j2_theory, fitted, given };

// "zero", "j2" (or "j2_theory"), "fitted". Throws std::invalid_argument for anything else.
KappaMode parse_kappa_mode(std::string_view text);
std::string to_string(KappaMode mode);

struct KappaFit {
  double kappa = 0.0;
  EquationResidual residual;  // of the reference strategy with the fitted κ
};

// One scalar κ minimising ‖A(κ) X_ref − B‖² over all equation rows (all rows are in m/s, equally weighted),
// searched on |κ| ≤ half_width: a scan then a golden-section refinement. The half-width keeps κ ψ_max well
// inside one period of the periodic terms (0.005 · 300 rad = 1.5 rad), so the minimum found is the one the
// physics intends. Throws std::invalid_argument for an empty strategy or invalid B.
KappaFit fit_kappa(const Strategy& reference, const DeviationVector& b, double half_width = 5e-3);

// κ for a mode: zero → 0, j2_theory → kappa_j2_theory(orbit), fitted → fit_kappa(reference, b), given → value.
double select_kappa(KappaMode mode, const ReferenceOrbit& orbit, const Strategy* reference, const DeviationVector& b,
                    double given_value);

}  // namespace gnc::rendezvous
