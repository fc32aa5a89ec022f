// The seed's reference strategies (Tables 1, 3, 5) against their deviation vectors, with the typo corrections
// of docs/design.md §10, for the three choices of κ (issue 4 item 5).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "rendezvous/kappa.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

using test::load_seed_case;
using test::seed_case_files;

void print_rows(const std::string& label, double kappa, const EquationResidual& r) {
  std::cout << "  " << label << " kappa=" << kappa << " residual rows (m/s):";
  for (Eigen::Index i = 0; i < r.rows_mps.size(); ++i) std::cout << ' ' << r.rows_mps[i];
  std::cout << "\n";
}

class SeedReference : public ::testing::TestWithParam<std::string> {};

// With κ fitted per case (one scalar) every row is reproduced to ≤ 1 m/s (the printed ψ carry 0.005 rad of
// rounding, worth up to 3·0.005·|T₁| ≈ 2 m/s on the phase row, so 1 m/s is about the data's resolution).
TEST_P(SeedReference, FittedKappaReproducesEveryRowWithinOneMeterPerSecond) {
  const auto c = load_seed_case(GetParam());
  const auto fit = fit_kappa(*c.reference, c.b);
  print_rows(GetParam() + " fitted", fit.kappa, fit.residual);
  EXPECT_LE(fit.residual.max_abs_mps, 1.0);
  // The fitted value is the signature of J2 apsidal motion: within 20 % of the theory value.
  const double theory = kappa_j2_theory(c.orbit);
  EXPECT_GT(fit.kappa, 0.8 * theory);
  EXPECT_LT(fit.kappa, 1.2 * theory);
}

// With the J2 theory κ the rows agree to ≤ 10 m/s: the 10 % difference from the fitted κ, times ψ₁ ≈ 290 rad,
// shifts the periodic terms by ≈ 0.02 rad, i.e. a few m/s on burns of 100–150 m/s.
TEST_P(SeedReference, J2TheoryKappaReproducesEveryRowWithinTenMetersPerSecond) {
  const auto c = load_seed_case(GetParam());
  const double kappa = kappa_j2_theory(c.orbit);
  const auto r = LinearModel(kappa).residual(*c.reference, c.b);
  print_rows(GetParam() + " j2", kappa, r);
  EXPECT_LE(r.max_abs_mps, 10.0);
}

// With κ = 0 (Kuzmak's Keplerian model) the tables do not satisfy the equations: κ ψ₁ ≈ 0.17 rad of
// periodic-term phase is missing, i.e. tens of m/s.
TEST_P(SeedReference, ZeroKappaMissesByTensOfMetersPerSecond) {
  const auto c = load_seed_case(GetParam());
  const auto r = LinearModel(0.0).residual(*c.reference, c.b);
  print_rows(GetParam() + " zero", 0.0, r);
  EXPECT_GE(r.max_abs_mps, 10.0);
}

// B₁ + B₃ = ΣT holds for the printed tables to their rounding (0.0005 m/s per printed value).
TEST_P(SeedReference, DeltaAIdentityAndPrintedTotal) {
  const auto c = load_seed_case(GetParam());
  double sum_t = 0.0;
  for (const auto& m : c.reference->maneuvers) sum_t += m.t_mps;
  EXPECT_NEAR(c.b[0] + c.b[2], sum_t, 0.004);
  // Printed totals are rounded to 0.01 (case 1 prints 101.69 for 101.698).
  EXPECT_NEAR(c.reference->total_dv_mps(), *c.reference_total_dv_mps, 0.011);
}

INSTANTIATE_TEST_SUITE_P(rendezvous_AtvCases, SeedReference, ::testing::ValuesIn(seed_case_files()));

TEST(rendezvous_SeedReference, KappaSelection) {
  const auto c = load_seed_case("atv_case2_coplanar.json");
  EXPECT_EQ(select_kappa(KappaMode::zero, c.orbit, nullptr, c.b, 0.0), 0.0);
  EXPECT_EQ(select_kappa(KappaMode::given, c.orbit, nullptr, c.b, 1e-4), 1e-4);
  EXPECT_EQ(select_kappa(KappaMode::j2_theory, c.orbit, nullptr, c.b, 0.0), kappa_j2_theory(c.orbit));
  EXPECT_THROW(select_kappa(KappaMode::fitted, c.orbit, nullptr, c.b, 0.0), std::invalid_argument);
  EXPECT_THROW(select_kappa(KappaMode::given, c.orbit, nullptr, c.b, 0.5), std::invalid_argument);
  EXPECT_EQ(parse_kappa_mode("j2"), KappaMode::j2_theory);
  EXPECT_THROW(parse_kappa_mode("J3"), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::rendezvous
