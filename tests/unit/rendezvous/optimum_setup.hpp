#pragma once
// A seed case prepared for the constrained optimum: its κ-fitted model, the 72-h grid at 1° plus the split's
// second application point, the reference strategy (solved at the seed's points) and the α = 0.5 split.
#include <string>
#include <utility>
#include <vector>

#include "rendezvous/optimum.hpp"
#include "rendezvous/solve.hpp"
#include "rendezvous/split.hpp"
#include "seed_cases.hpp"

namespace gnc::rendezvous::test {

struct OptimumSetup {
  RendezvousCase c;
  LinearModel model;
  std::vector<GridPoint> grid;  // 72 h at 1°, plus the reference points and the split's second point
  Solution reference;
  SplitResult split;
  OptimumOptions options;
};

inline OptimumSetup prepare_optimum(const std::string& file) {
  auto c = load_seed_case(file);
  const LinearModel model(case_kappa(c));
  auto grid = optimum_grid(c);
  const auto reference = solve_strategy(model, c.points, c.b);
  const auto split = split_first_maneuver(
      model, c.points, c.b,
      {0.5, c.mode == CaseMode::noncoplanar ? WeightForm::lateral_in_first : WeightForm::uniform});
  grid.push_back({split.second_psi_rad, revolution_of(*c.rendezvous, split.second_psi_rad)});
  OptimumOptions options;
  options.components = c.optimum->components.value_or(default_optimum_components(c.mode));
  return {std::move(c), model, std::move(grid), reference, split, options};
}

}  // namespace gnc::rendezvous::test
