#pragma once
// Screening of a plan before it flies (docs/design.md §8): predicted propellant and the SSV verdicts along the planned
// path, sampled like the plan message.
#include <string>

#include "thermal/ssv_report.hpp"
#include "thermal/ssv_thresholds.hpp"
#include "trajectory/sample.hpp"

namespace gnc::maneuver {

struct Screening {
  double predicted_propellant_kg = 0.0;
  double eigenaxis_propellant_kg = 0.0;
  thermal::SsvReport ssv;
  std::string verdict;  // one line
};

Screening screen(const trajectory::Trajectory& planned, double predicted_propellant_kg, double eigenaxis_propellant_kg,
                 const thermal::SsvThresholds& thresholds);

}  // namespace gnc::maneuver
