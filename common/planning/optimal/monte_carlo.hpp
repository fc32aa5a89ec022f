#pragma once
// Monte Carlo of a plan flown closed loop (docs/design.md §12 `montecarlo`, issue 5 item 3): the plan is solved once on
// the nominal model; each run flies it through the actuator simulator's core with a dispersed *truth* model
// and a dispersed initial state, and records the propellant and both SSV metrics of the flown path.
//
// Dispersions (per run, independent):
//  * inertia: every element J_ij (i ≤ j, mirrored) scaled by (1 + δ_ij), δ_ij uniform in ±inertia_fraction;
//    a draw that is not a physical inertia (not positive definite, or principal moments violating the triangle
//    inequality λ_a + λ_b ≥ λ_c) is redrawn, so every sample is within the bound element by element AND physical;
//  * initial attitude: a rotation of angle uniform in [0, attitude_deg] about a uniformly random axis
//    (so the error angle itself is bounded by attitude_deg);
//  * initial rate: each body component offset uniform in ±rate_deg_per_s;
//  * density: ρ0 scaled by a log-uniform factor in [density_min, density_max] (×0.5 to ×2 is symmetric in ratio).
// The random stream is SplitMix64 seeded from (seed, run index) and turned into doubles by the top 53 bits, so a
// run's draw depends only on the seed and its index (same on every platform and thread count).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planning/optimal/plan_screening.hpp"

namespace gnc::planning::optimal {

struct DispersionSpec {
  double inertia_fraction = 0.05;
  double attitude_deg = 1.0;
  double rate_deg_per_s = 0.01;
  double density_min = 0.5, density_max = 2.0;
};

// Throws std::invalid_argument for negative or non-finite bounds, inertia_fraction ≥ 0.5, or a density range
// that is not 0 < min ≤ max.
void validate_dispersion(const DispersionSpec& spec);

struct Dispersion {
  math::Mat3 inertia_kg_m2 = math::Mat3::Identity();
  math::Vec3 attitude_rotation_rad = math::Vec3::Zero();  // rotation vector of the initial attitude error (body)
  math::Vec3 rate_offset_rad_per_s = math::Vec3::Zero();  // added to the initial w_B
  double density_scale = 1.0;
  int inertia_redraws = 0;  // non-physical draws rejected
};

// A deterministic stream of uniform doubles in [0, 1).
class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t index);
  std::uint64_t next_u64();
  double uniform();                          // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t state_;
};

// True when J is symmetric positive definite and its principal moments satisfy the triangle inequality.
bool physical_inertia(const math::Mat3& J);

Dispersion sample_dispersion(const spacecraft::SpacecraftModel& nominal, const DispersionSpec& spec,
                             RandomStream& random);

// The nominal model with the dispersed inertia (and its inverse) and density.
spacecraft::SpacecraftModel dispersed_model(const spacecraft::SpacecraftModel& nominal, const Dispersion& d);

struct MonteCarloRun {
  int index = 0;
  Dispersion dispersion;
  double propellant_kg = 0.0;
  double final_attitude_error_deg = 0.0, max_tracking_error_deg = 0.0;
  std::optional<double> min_avg_rate_deg_per_min;
  bool rate_ssv = false, dwell_ssv = false, tracked_throughout = true;
  double max_cone_dwell_min = 0.0;
};

struct Statistics {
  std::size_t count = 0;
  double mean = 0.0, std = 0.0, min = 0.0, max = 0.0, p05 = 0.0, p50 = 0.0, p95 = 0.0;
};
// Sample statistics (std with n − 1; percentiles by linear interpolation between order statistics). Empty
// input gives count 0 and zeros.
Statistics statistics(std::vector<double> values);

struct FlightOptions {
  double control_rate_hz = 10.0;
  double sample_dt_s = 1.0;
};

// Flies `reference` over [t0, tf] with the truth model from the reference's start state perturbed by `d`
// (attitude and rate), returning the run's metrics.
MonteCarloRun fly_dispersed(const ReferenceSource& reference, double t0_s, double tf_s, const math::Quat& q_B_Lf,
                            const spacecraft::SpacecraftModel& nominal, const ephem::EphemerisModel& ephemeris,
                            const thermal::SsvThresholds& thresholds, const Dispersion& d,
                            const FlightOptions& options = {});

}  // namespace gnc::planning::optimal
