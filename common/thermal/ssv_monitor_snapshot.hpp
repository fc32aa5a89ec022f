#pragma once
// The streaming SSV monitor's whole state as JSON: the open forward windows (sample times, cumulative sun
// angle, sunlit runs), the last sample, the rate summary and the dwell accumulators of the direction grid.
// Compact by construction, since the thermal monitor checkpoints it about once per wall second: columns of
// numbers instead of objects, the sunlit flags as run lengths (the eclipse counts follow from them), and the
// grid's ≈ 1.3 million accumulators sparse (runs of non-zero ones, in their common unit, as steps). Exact: a
// monitor restored from it continues bit-identically. The thresholds are checked on restore and the grid's
// size must match (the restored monitor is built from the same configuration).
// Size at 10 Hz: ≈ 0.3 MB for the 20-min window plus 0.2 MB (20 min) to 1.0 MB (a 93-min maneuver) of dwell
// accumulators as JSON text; about half as CBOR (persist::PayloadEncoding::kCbor).
#include <nlohmann/json.hpp>

#include "thermal/ssv_stream.hpp"

namespace gnc::thermal {

inline constexpr const char* kSsvMonitorSnapshotSchema = "gnc.ssv_monitor";
inline constexpr int kSsvMonitorSnapshotVersion = 1;

nlohmann::json snapshot(const SsvMonitor& monitor);

// Throws std::invalid_argument (the monitor unchanged) for another schema or version, other thresholds or
// grid, a missing or mistyped key, or an inconsistent state (indices out of range, times not increasing, the
// last sample not the newest window entry, ...).
void restore(SsvMonitor& monitor, const nlohmann::json& snapshot);

}  // namespace gnc::thermal
