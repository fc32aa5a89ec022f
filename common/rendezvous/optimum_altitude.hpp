#pragma once
// The altitude floor of the constrained optimum (optimum.hpp, "Altitude floor"): the sampled free drift, the check
// of a strategy at every sample and the rows (cutting planes) it generates. Internal to gnc_rendezvous.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rendezvous/optimum_purify.hpp"

namespace gnc::rendezvous::detail {

struct AltitudeSamples {
  std::vector<double> psi;   // from the grid's first point to rendezvous, every kAltitudeSampleStepRad
  std::vector<double> free;  // free drift d₁ at each
  double bound = 0.0;        // n (h_ref − h_min), m/s
  double mean_motion_rad_per_s = 0.0;
};

// The samples of `floor` over the problem's grid. Throws std::invalid_argument for bad floor values. When the
// chaser is below the floor at the grid's first point (where no impulse can move it), returns the reason instead.
std::optional<std::string> altitude_samples(const LinearModel& model, const DeviationVector& b, const Problem& p,
                                            const AltitudeFloor& floor, AltitudeSamples& out,
                                            double& start_altitude_m);

struct AltitudeCheck {
  double min_linear_altitude_m = 0.0;  // of the strategy
  std::vector<int> cuts;               // samples that are local minima below the floor by > kAltitudeToleranceM
  std::vector<double> excess;          // per sample: d₁ − bound (> 0: below the floor)
};

// The strategy `f` at every sample.
AltitudeCheck check_altitude(const Problem& p, const AltitudeSamples& s, const AltitudeFloor& floor,
                             const FixedDirections& f);

// Adds a row for every cut not yet in the problem, and the averaged row of every revolution whose mean is below
// the floor (once per revolution, `windows_added`). Returns the rows added.
int add_altitude_rows(Problem& p, const AltitudeSamples& s, const AltitudeCheck& check,
                      std::set<std::size_t>& windows_added);

}  // namespace gnc::rendezvous::detail
