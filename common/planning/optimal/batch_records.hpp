#pragma once
// Fixed-length records of the batch results, as doubles, for moving them between processes (gnc-analyze --mpi,
// docs/deployment.md). Every field goes through a double exactly: integers and flags are small, and an absent
// optional is a flag plus a zero, so decode(encode(r)) == r bit for bit.
#include <span>
#include <vector>

#include "planning/optimal/monte_carlo.hpp"
#include "planning/optimal/plan_screening.hpp"

namespace gnc::planning::optimal {

constexpr std::size_t kMonteCarloRecordSize = 27;
constexpr std::size_t kBetaSweepRecordSize = 7;

std::vector<double> encode(const MonteCarloRun& run);
// Throws std::invalid_argument when `record` is not kMonteCarloRecordSize long.
MonteCarloRun decode_monte_carlo_run(std::span<const double> record);

std::vector<double> encode(const BetaSweepRow& row);
// Throws std::invalid_argument when `record` is not kBetaSweepRecordSize long.
BetaSweepRow decode_beta_sweep_row(std::span<const double> record);

}  // namespace gnc::planning::optimal
