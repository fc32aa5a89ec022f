// Batch records (gnc-analyze --mpi): a run or a sweep row survives encode/decode bit for bit, absent optionals
// included, and a record of the wrong length is refused.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "../planning_test_models.hpp"
#include "planning/optimal/batch_records.hpp"

using namespace gnc::planning::optimal;

namespace {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

MonteCarloRun sampled_run(std::uint64_t seed, int index) {
  const auto model = gnc::planning::test::iss_model();
  RandomStream rs(seed, static_cast<std::uint64_t>(index));
  MonteCarloRun r;
  r.index = index;
  r.dispersion = sample_dispersion(model, {}, rs);
  // Metrics with full 53-bit mantissas, not round numbers.
  r.propellant_kg = rs.uniform(1.0, 10.0);
  r.final_attitude_error_deg = rs.uniform();
  r.max_tracking_error_deg = rs.uniform();
  r.min_avg_rate_deg_per_min = rs.uniform(0.0, 5.0);
  r.max_cone_dwell_min = rs.uniform(0.0, 30.0);
  r.rate_ssv = true;
  r.tracked_throughout = false;
  return r;
}

}  // namespace

TEST(BatchRecords, MonteCarloRunRoundTripsBitForBit) {
  for (int i = 0; i < 20; ++i) {
    const MonteCarloRun r = sampled_run(42, i);
    const auto record = encode(r);
    ASSERT_EQ(record.size(), kMonteCarloRecordSize);
    const MonteCarloRun back = decode_monte_carlo_run(record);
    EXPECT_EQ(back.index, r.index);
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) EXPECT_EQ(bits(back.dispersion.inertia_kg_m2(a, b)), bits(r.dispersion.inertia_kg_m2(a, b)));
      EXPECT_EQ(bits(back.dispersion.attitude_rotation_rad(a)), bits(r.dispersion.attitude_rotation_rad(a)));
      EXPECT_EQ(bits(back.dispersion.rate_offset_rad_per_s(a)), bits(r.dispersion.rate_offset_rad_per_s(a)));
    }
    EXPECT_EQ(bits(back.dispersion.density_scale), bits(r.dispersion.density_scale));
    EXPECT_EQ(back.dispersion.inertia_redraws, r.dispersion.inertia_redraws);
    EXPECT_EQ(bits(back.propellant_kg), bits(r.propellant_kg));
    EXPECT_EQ(bits(back.final_attitude_error_deg), bits(r.final_attitude_error_deg));
    EXPECT_EQ(bits(back.max_tracking_error_deg), bits(r.max_tracking_error_deg));
    ASSERT_TRUE(back.min_avg_rate_deg_per_min.has_value());
    EXPECT_EQ(bits(*back.min_avg_rate_deg_per_min), bits(*r.min_avg_rate_deg_per_min));
    EXPECT_EQ(bits(back.max_cone_dwell_min), bits(r.max_cone_dwell_min));
    EXPECT_EQ(back.rate_ssv, r.rate_ssv);
    EXPECT_EQ(back.dwell_ssv, r.dwell_ssv);
    EXPECT_EQ(back.tracked_throughout, r.tracked_throughout);
  }
}

TEST(BatchRecords, AbsentSunlitWindowStaysAbsent) {
  MonteCarloRun r = sampled_run(7, 3);
  r.min_avg_rate_deg_per_min.reset();
  EXPECT_FALSE(decode_monte_carlo_run(encode(r)).min_avg_rate_deg_per_min.has_value());
  BetaSweepRow row{-75.0, std::nullopt, false, 12.5, false, 0};
  EXPECT_FALSE(decode_beta_sweep_row(encode(row)).min_avg_rate_deg_per_min.has_value());
}

TEST(BatchRecords, BetaSweepRowRoundTrips) {
  const BetaSweepRow row{-72.5, 0.1234567890123456789, true, 20.40000000000001, true, 3};
  const auto record = encode(row);
  ASSERT_EQ(record.size(), kBetaSweepRecordSize);
  const BetaSweepRow back = decode_beta_sweep_row(record);
  EXPECT_EQ(bits(back.beta_deg), bits(row.beta_deg));
  ASSERT_TRUE(back.min_avg_rate_deg_per_min.has_value());
  EXPECT_EQ(bits(*back.min_avg_rate_deg_per_min), bits(*row.min_avg_rate_deg_per_min));
  EXPECT_EQ(back.rate_ssv, row.rate_ssv);
  EXPECT_EQ(bits(back.max_cone_dwell_min), bits(row.max_cone_dwell_min));
  EXPECT_EQ(back.dwell_ssv, row.dwell_ssv);
  EXPECT_EQ(back.sunlit_windows, row.sunlit_windows);
}

TEST(BatchRecords, WrongLengthIsRefused) {
  std::vector<double> short_record(kMonteCarloRecordSize - 1, 0.0);
  EXPECT_THROW(decode_monte_carlo_run(short_record), std::invalid_argument);
  std::vector<double> long_record(kBetaSweepRecordSize + 1, 0.0);
  EXPECT_THROW(decode_beta_sweep_row(long_record), std::invalid_argument);
}
