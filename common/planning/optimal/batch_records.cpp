#include "planning/optimal/batch_records.hpp"

#include <stdexcept>
#include <string>

namespace gnc::planning::optimal {

namespace {

void check_size(std::span<const double> record, std::size_t expected, const char* what) {
  if (record.size() != expected)
    throw std::invalid_argument(std::string(what) + " record has " + std::to_string(record.size()) + " values, expected " +
                                std::to_string(expected));
}

// Reads a record front to back.
struct Reader {
  std::span<const double> r;
  std::size_t i = 0;
  double next() { return r[i++]; }
  bool flag() { return next() != 0.0; }
  int integer() { return static_cast<int>(next()); }
};

}  // namespace

std::vector<double> encode(const MonteCarloRun& run) {
  const Dispersion& d = run.dispersion;
  std::vector<double> v;
  v.reserve(kMonteCarloRecordSize);
  v.push_back(run.index);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v.push_back(d.inertia_kg_m2(i, j));
  for (int i = 0; i < 3; ++i) v.push_back(d.attitude_rotation_rad(i));
  for (int i = 0; i < 3; ++i) v.push_back(d.rate_offset_rad_per_s(i));
  v.push_back(d.density_scale);
  v.push_back(d.inertia_redraws);
  v.push_back(run.propellant_kg);
  v.push_back(run.final_attitude_error_deg);
  v.push_back(run.max_tracking_error_deg);
  v.push_back(run.min_avg_rate_deg_per_min ? 1.0 : 0.0);
  v.push_back(run.min_avg_rate_deg_per_min.value_or(0.0));
  v.push_back(run.rate_ssv ? 1.0 : 0.0);
  v.push_back(run.dwell_ssv ? 1.0 : 0.0);
  v.push_back(run.tracked_throughout ? 1.0 : 0.0);
  v.push_back(run.max_cone_dwell_min);
  return v;
}

MonteCarloRun decode_monte_carlo_run(std::span<const double> record) {
  check_size(record, kMonteCarloRecordSize, "Monte Carlo run");
  Reader in{record};
  MonteCarloRun run;
  run.index = in.integer();
  Dispersion& d = run.dispersion;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d.inertia_kg_m2(i, j) = in.next();
  for (int i = 0; i < 3; ++i) d.attitude_rotation_rad(i) = in.next();
  for (int i = 0; i < 3; ++i) d.rate_offset_rad_per_s(i) = in.next();
  d.density_scale = in.next();
  d.inertia_redraws = in.integer();
  run.propellant_kg = in.next();
  run.final_attitude_error_deg = in.next();
  run.max_tracking_error_deg = in.next();
  const bool has_rate = in.flag();
  const double rate = in.next();
  if (has_rate) run.min_avg_rate_deg_per_min = rate;
  run.rate_ssv = in.flag();
  run.dwell_ssv = in.flag();
  run.tracked_throughout = in.flag();
  run.max_cone_dwell_min = in.next();
  return run;
}

std::vector<double> encode(const BetaSweepRow& row) {
  return {row.beta_deg,
          row.min_avg_rate_deg_per_min ? 1.0 : 0.0,
          row.min_avg_rate_deg_per_min.value_or(0.0),
          row.rate_ssv ? 1.0 : 0.0,
          row.max_cone_dwell_min,
          row.dwell_ssv ? 1.0 : 0.0,
          static_cast<double>(row.sunlit_windows)};
}

BetaSweepRow decode_beta_sweep_row(std::span<const double> record) {
  check_size(record, kBetaSweepRecordSize, "beta sweep");
  Reader in{record};
  BetaSweepRow row;
  row.beta_deg = in.next();
  const bool has_rate = in.flag();
  const double rate = in.next();
  if (has_rate) row.min_avg_rate_deg_per_min = rate;
  row.rate_ssv = in.flag();
  row.max_cone_dwell_min = in.next();
  row.dwell_ssv = in.flag();
  row.sunlit_windows = static_cast<std::size_t>(in.next());
  return row;
}

}  // namespace gnc::planning::optimal
