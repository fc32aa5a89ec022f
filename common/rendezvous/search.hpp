#pragma once
// Search of admissible application points for the minimum total Δv F = Σ |Δv_i| (seed eq. 3): every
// combination of one candidate point per window is solved exactly (the layouts must make square systems:
// as many unknown components as rows of B) and the cheapest is kept. Coplanar searches use T (or T and N)
// components with a 4-row B; non-coplanar ones add W components and use 6 rows.
#include <cstdint>
#include <vector>

#include "rendezvous/case_types.hpp"
#include "rendezvous/linear_model.hpp"
#include "rendezvous/solve.hpp"

namespace gnc::rendezvous {

struct SearchWindow {
  std::vector<double> psi_candidates_rad;
  Components components{};
};

struct SearchResult {
  Solution best;
  std::vector<ApplicationPoint> best_points;  // one per window, in window order
  std::uint64_t combinations_evaluated = 0;
  std::uint64_t combinations_singular = 0;  // skipped: singular systems
};

// Throws std::invalid_argument for an empty window list or window, a layout that is not square, more than
// `max_combinations` combinations, or when every combination is singular.
SearchResult search_min_total_dv(const LinearModel& model, const std::vector<SearchWindow>& windows,
                                 const DeviationVector& b, std::uint64_t max_combinations = 200'000'000ULL);

}  // namespace gnc::rendezvous
