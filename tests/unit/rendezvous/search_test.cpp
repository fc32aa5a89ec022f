// Search of admissible application points for the minimum total Δv (seed eq. 3).
#include <gtest/gtest.h>

#include <iostream>
#include <limits>

#include "rendezvous/bounds.hpp"
#include "rendezvous/search.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

using test::load_seed_case;

// The reference points as given by revolution and argument of latitude (they lie on the search grids).
std::vector<ApplicationPoint> grid_reference_points(const RendezvousCase& c, const nlohmann::json& rows) {
  std::vector<ApplicationPoint> pts;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double psi = psi_of(*c.rendezvous, rows[i].at("rev").get<int>(),
                              rows[i].at("u_deg").get<double>() * M_PI / 180.0);
    pts.push_back({psi, c.points[i].components});
  }
  return pts;
}

class SeedSearch : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(SeedSearch, NeverAboveTheReferencePointsAndSatisfiesTheEquations) {
  const auto& [file, table] = GetParam();
  const auto c = load_seed_case(file);
  const LinearModel model(case_kappa(c));
  const auto windows = search_windows(c);
  const auto result = search_min_total_dv(model, windows, c.b);
  const auto rows = test::load_seed_json(file).at("seed").at("printed").at(table).at("rows");
  const auto at_reference = solve_strategy(model, grid_reference_points(c, rows), c.b);
  std::cout << "  " << file << ": search F = " << result.best.strategy.total_dv_mps()
            << " m/s over " << result.combinations_evaluated << " combinations; at the reference points F = "
            << at_reference.strategy.total_dv_mps() << " m/s\n";
  EXPECT_LE(result.best.strategy.total_dv_mps(), at_reference.strategy.total_dv_mps() + 1e-9);
  EXPECT_LE(result.best.residual.relative, 1e-9);
  EXPECT_EQ(result.best_points.size(), windows.size());
}

INSTANTIATE_TEST_SUITE_P(rendezvous_AtvCases, SeedSearch,
    ::testing::Values(std::pair<std::string, std::string>{"atv_case1_coplanar.json", "table1_reference"},
                      std::pair<std::string, std::string>{"atv_case2_coplanar.json", "table3_reference"},
                      std::pair<std::string, std::string>{"atv_case3_noncoplanar.json", "table5_reference"}));

TEST(rendezvous_Search, MatchesBruteForceOverSolveStrategy) {
  const LinearModel model(6e-4);
  const DeviationVector b = (DeviationVector(4) << -50.792, -208.262, 192.973, -119708.0).finished();
  const Components t{true, false, false};
  const std::vector<SearchWindow> windows{{{289.0, 288.6, 288.2}, t},
                                          {{285.5, 285.2, 284.9}, t},
                                          {{2.8, 2.4, 2.0}, t},
                                          {{0.3, 0.16, 0.05}, t}};
  double best = std::numeric_limits<double>::infinity();
  for (double a : windows[0].psi_candidates_rad)
    for (double b2 : windows[1].psi_candidates_rad)
      for (double c : windows[2].psi_candidates_rad)
        for (double d : windows[3].psi_candidates_rad) {
          best = std::min(best, solve_strategy(model, {{a, t}, {b2, t}, {c, t}, {d, t}}, b).strategy.total_dv_mps());
        }
  const auto r = search_min_total_dv(model, windows, b);
  EXPECT_EQ(r.combinations_evaluated, 81u);
  EXPECT_NEAR(r.best.strategy.total_dv_mps(), best, 1e-9 * best);
}

// Coplanar with radial components: two T+N windows make a square 4 × 4 system; the result satisfies the
// equations, never costs less than the lower bound, and uses its radial components.
TEST(rendezvous_Search, TangentialAndRadialWindows) {
  const auto c = load_seed_case("atv_case2_coplanar.json");
  const LinearModel model(case_kappa(c));
  const Components tn{true, true, false};
  SearchWindow first{{}, tn};
  SearchWindow last{{}, tn};
  for (int k = 0; k < 60; ++k) first.psi_candidates_rad.push_back(286.0 + 0.05 * k);
  for (int k = 0; k < 60; ++k) last.psi_candidates_rad.push_back(0.1 + 0.05 * k);
  const auto r = search_min_total_dv(model, {first, last}, c.b);
  EXPECT_LE(r.best.residual.relative, 1e-9);
  EXPECT_GE(r.best.strategy.total_dv_mps(), lower_bound(c.b).total_mps - 1e-9);
  EXPECT_NE(r.best.strategy.maneuvers.front().n_mps, 0.0);
}

TEST(rendezvous_Search, RejectsBadWindows) {
  const LinearModel model(0.0);
  const DeviationVector b = DeviationVector::Ones(4);
  const Components t{true, false, false};
  EXPECT_THROW(search_min_total_dv(model, {}, b), std::invalid_argument);
  EXPECT_THROW(search_min_total_dv(model, {{{1.0}, t}, {{2.0}, t}, {{3.0}, t}}, b), std::invalid_argument);
  EXPECT_THROW(search_min_total_dv(model, {{{1.0}, t}, {{}, t}, {{3.0}, t}, {{4.0}, t}}, b), std::invalid_argument);
  EXPECT_THROW(search_min_total_dv(model, {{{1.0}, t}, {{-2.0}, t}, {{3.0}, t}, {{4.0}, t}}, b),
               std::invalid_argument);
  std::vector<double> many(200);
  for (std::size_t i = 0; i < many.size(); ++i) many[i] = double(i);
  EXPECT_THROW(search_min_total_dv(model, {{many, t}, {many, t}, {many, t}, {many, t}}, b, 1'000'000),
               std::invalid_argument);
  // Every combination singular (all windows at the same single point).
  EXPECT_THROW(search_min_total_dv(model, {{{1.0}, t}, {{1.0}, t}, {{1.0}, t}, {{1.0}, t}}, b),
               std::invalid_argument);
}

TEST(rendezvous_ApplicationPoints, RevolutionAndArgumentOfLatitudeRoundTrip) {
  const RendezvousPoint rdv{48, 162.03 * M_PI / 180.0};
  EXPECT_NEAR(psi_of(rdv, 1, 130.0 * M_PI / 180.0), 295.87, 0.005);  // Table 1, φ₁ corrected
  EXPECT_NEAR(psi_of(rdv, 48, 150.0 * M_PI / 180.0), 0.21, 0.005);
  const double psi = psi_of(rdv, 47, 315.0 * M_PI / 180.0);
  EXPECT_EQ(revolution_of(rdv, psi), 47);
  EXPECT_NEAR(u_of(rdv, psi), 315.0 * M_PI / 180.0, 1e-12);
  EXPECT_THROW(psi_of(rdv, 48, 170.0 * M_PI / 180.0), std::invalid_argument);  // after rendezvous
  const auto g = window_grid(rdv, {48, 48, 120.0 * M_PI / 180.0, 170.0 * M_PI / 180.0, {}}, M_PI / 180.0);
  EXPECT_EQ(g.size(), 43u);  // 120..162 deg: the points after u_RDV are not admissible
  EXPECT_THROW(window_grid(rdv, {49, 49, 0.0, 1.0, {}}, 0.1), std::invalid_argument);  // empty window
  EXPECT_THROW(window_grid(rdv, {1, 1, 1.0, 0.5, {}}, 0.1), std::invalid_argument);
  EXPECT_THROW(window_grid(rdv, {1, 1, 0.0, 1.0, {}}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::rendezvous
