#pragma once
// Screening of a plan before it flies (docs/design.md §8): predicted propellant and the SSV verdicts along the planned
// path, sampled like the plan message.
#include <optional>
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

// A plan whose screening predicts an SSV is flown only when its command accepted that (docs/design.md §11): the
// reason to refuse it, naming each predicted violation with its value, or empty when it may fly.
std::optional<std::string> ssv_refusal(const Screening& screening, bool accept_ssv, const thermal::SsvThresholds& thresholds);

}  // namespace gnc::maneuver
