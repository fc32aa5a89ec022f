// The splitting method (seed eqs 5–16) on the three ATV cases (Tables 2, 4, 6, 7; Figs 1–3).
#include <gtest/gtest.h>

#include <iostream>

#include "rendezvous/split.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

using test::load_seed_case;

struct SplitCase {
  std::string file;
  WeightForm form;
};

class SeedSplit : public ::testing::TestWithParam<SplitCase> {};

// α = 0.5: both parts of the first burn are about half of the reference's first burn (the first part is α T₁
// of subsystem 1, whose solution differs from the printed reference by the κ fit's ≤ 1 m/s; the second part
// sits one revolution later, where the phase equation's −3ψ lever is 6π smaller — a few %), and F stays within
// 1 % of the reference's printed F (seed: +0.0 to +0.8 %).
TEST_P(SeedSplit, HalfSplitHalvesTheFirstBurnAndKeepsTheCost) {
  const auto& [file, form] = GetParam();
  const auto c = load_seed_case(file);
  const LinearModel model(case_kappa(c));
  const Strategy& reference = *c.reference;  // Tables 1, 3, 5
  const double first_ref = reference.maneuvers.front().dv_mps();
  const auto r = split_first_maneuver(model, c.points, c.b, {0.5, form});
  std::cout << "  " << file << (form == WeightForm::uniform ? " uniform" : " form16") << ": reference F = "
            << reference.total_dv_mps() << ", split F = " << r.strategy.total_dv_mps() << " ("
            << 100.0 * (r.strategy.total_dv_mps() / reference.total_dv_mps() - 1.0) << " %), parts "
            << r.first_part_mps << " + " << r.second_part_mps << " (first burn " << first_ref << ")\n";
  EXPECT_NEAR(r.first_part_mps, 0.5 * first_ref, 0.10 * 0.5 * first_ref);
  EXPECT_NEAR(r.second_part_mps, 0.5 * first_ref, 0.10 * 0.5 * first_ref);
  EXPECT_NEAR(r.strategy.total_dv_mps(), reference.total_dv_mps(), 0.01 * reference.total_dv_mps());
  EXPECT_LE(r.residual.relative, 1e-9);
  EXPECT_EQ(r.strategy.maneuvers.size(), c.points.size() + 1);
  EXPECT_NEAR(r.first_psi_rad - r.second_psi_rad, 2.0 * M_PI, 1e-12);
}

// Against the printed split tables: with the fitted κ the tables' maneuvers are reproduced to 1.5 m/s
// (the printed ψ carry 0.005 rad rounding; the fitted κ reproduces the reference only to ≤ 1 m/s per row).
TEST_P(SeedSplit, ReproducesThePrintedSplitTable) {
  const auto& [file, form] = GetParam();
  const auto c = load_seed_case(file);
  const LinearModel model(case_kappa(c));
  const auto seed = test::load_seed_json(file).at("seed").at("split_reference");
  const Strategy printed = test::strategy_from_json(seed.at("maneuvers"));
  const auto r = split_first_maneuver(model, c.points, c.b, {seed.at("alpha").get<double>(), form});
  ASSERT_EQ(r.strategy.maneuvers.size(), printed.maneuvers.size());
  for (std::size_t i = 0; i < printed.maneuvers.size(); ++i) {
    EXPECT_NEAR(r.strategy.maneuvers[i].psi_rad, printed.maneuvers[i].psi_rad, 0.006) << i;
    EXPECT_NEAR(r.strategy.maneuvers[i].t_mps, printed.maneuvers[i].t_mps, 1.5) << i;
    EXPECT_NEAR(r.strategy.maneuvers[i].w_mps, printed.maneuvers[i].w_mps, 0.1) << i;
  }
  EXPECT_NEAR(r.strategy.total_dv_mps(), seed.at("total_dv_mps").get<double>(),
              0.01 * seed.at("total_dv_mps").get<double>());
}

INSTANTIATE_TEST_SUITE_P(rendezvous_AtvCases, SeedSplit,
                         ::testing::Values(SplitCase{"atv_case1_coplanar.json", WeightForm::uniform},
                                           SplitCase{"atv_case2_coplanar.json", WeightForm::uniform},
                                           SplitCase{"atv_case3_noncoplanar.json", WeightForm::lateral_in_first}));

// Form (15) spreads the lateral correction over four maneuvers (Table 7) and costs more than form (16).
TEST(rendezvous_Split, Form15SpreadsTheLateralCorrection) {
  const auto c = load_seed_case("atv_case3_noncoplanar.json");
  const LinearModel model(case_kappa(c));
  const auto f15 = split_first_maneuver(model, c.points, c.b, {0.5, WeightForm::uniform});
  const auto f16 = split_first_maneuver(model, c.points, c.b, {0.5, WeightForm::lateral_in_first});
  int lateral = 0;
  for (const auto& m : f15.strategy.maneuvers) lateral += std::abs(m.w_mps) > 0.1 ? 1 : 0;
  EXPECT_EQ(lateral, 4);
  EXPECT_GT(f15.strategy.total_dv_mps(), f16.strategy.total_dv_mps());
  EXPECT_LE(f15.residual.relative, 1e-9);
  const auto ref = solve_strategy(model, c.points, c.b);
  EXPECT_NEAR(f15.strategy.maneuvers.front().w_mps, 0.5 * ref.strategy.maneuvers.front().w_mps, 1e-9);
}

// α sweep (Figs 1–3): α = 1 is the reference, α = 0 moves the whole first burn one revolution later; the
// first part is α T₁ throughout.
TEST(rendezvous_Split, AlphaSweepEndsAtTheReferenceAndAtTheMovedBurn) {
  const auto c = load_seed_case("atv_case2_coplanar.json");
  const LinearModel model(case_kappa(c));
  const auto ref = solve_strategy(model, c.points, c.b);
  const double t1 = ref.strategy.maneuvers.front().dv_mps();
  std::vector<double> alphas;
  for (int i = 0; i <= 10; ++i) alphas.push_back(0.1 * i);
  const auto sweep = alpha_sweep(model, c.points, c.b, WeightForm::uniform, alphas);
  ASSERT_EQ(sweep.size(), alphas.size());
  EXPECT_NEAR(sweep.back().total_dv_mps, ref.strategy.total_dv_mps(), 1e-9 * t1);
  EXPECT_NEAR(sweep.back().second_part_mps, 0.0, 1e-9 * t1);
  EXPECT_NEAR(sweep.front().first_part_mps, 0.0, 1e-9 * t1);
  for (const auto& p : sweep) EXPECT_NEAR(p.first_part_mps, p.alpha * t1, 1e-8 * t1);
}

TEST(rendezvous_Split, RejectsBadInputs) {
  const auto c = load_seed_case("atv_case2_coplanar.json");
  const LinearModel model(0.0);
  EXPECT_THROW(split_first_maneuver(model, c.points, c.b, {1.5, WeightForm::uniform}), std::invalid_argument);
  EXPECT_THROW(split_first_maneuver(model, c.points, c.b, {0.5, WeightForm::lateral_in_first}),
               std::invalid_argument);
  EXPECT_THROW(split_first_maneuver(model, c.points, c.b, {0.5, WeightForm::uniform, -400.0}),
               std::invalid_argument);  // second part after rendezvous
  EXPECT_THROW(split_first_maneuver(model, {c.points.front()}, c.b, {0.5, WeightForm::uniform}),
               std::invalid_argument);
  EXPECT_THROW(solve_split(model, seed_split_layouts(c.points), Eigen::VectorXd::Constant(4, 2.0), c.b),
               std::invalid_argument);
}

}  // namespace
}  // namespace gnc::rendezvous
