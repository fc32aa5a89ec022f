#pragma once
// SSV thresholds in snapshots: written beside the state and required to match on restore, since a state
// accumulated under other thresholds would not resume the same.
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "snapshot/snapshot_json.hpp"
#include "thermal/ssv_thresholds.hpp"

namespace gnc::thermal {

inline nlohmann::json thresholds_json(const SsvThresholds& t) {
  return {{"cone_half_angle_deg", t.cone_half_angle_deg},
          {"dwell_limit_min", t.dwell_limit_min},
          {"window_min", t.window_min},
          {"min_avg_rate_deg_per_min", t.min_avg_rate_deg_per_min}};
}

// Throws std::invalid_argument unless `j` holds exactly `expected` (bit for bit: the snapshot's own doubles).
inline void check_same_thresholds(const nlohmann::json& j, const SsvThresholds& expected) {
  if (!j.is_object()) throw std::invalid_argument("snapshot: 'thresholds' is not an object");
  const SsvThresholds found{snapshot::finite_number(j, "cone_half_angle_deg"), snapshot::finite_number(j, "dwell_limit_min"),
                            snapshot::finite_number(j, "window_min"), snapshot::finite_number(j, "min_avg_rate_deg_per_min")};
  if (found.cone_half_angle_deg != expected.cone_half_angle_deg || found.dwell_limit_min != expected.dwell_limit_min ||
      found.window_min != expected.window_min || found.min_avg_rate_deg_per_min != expected.min_avg_rate_deg_per_min)
    throw std::invalid_argument("snapshot: taken under other SSV thresholds " + j.dump() + ", this core has " +
                                thresholds_json(expected).dump());
}

}  // namespace gnc::thermal
