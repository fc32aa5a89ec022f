#pragma once
// The SSV report in the docs/design.md §12 JSON keys, and as readable lines.
#include <ostream>

#include <nlohmann/json.hpp>

#include "thermal/ssv_report.hpp"
#include "thermal/ssv_thresholds.hpp"

namespace gnc::analyze {

nlohmann::json ssv_json(const thermal::SsvReport& report, const thermal::SsvThresholds& thresholds);
void print_ssv(std::ostream& out, const thermal::SsvReport& report, const thermal::SsvThresholds& thresholds);

}  // namespace gnc::analyze
