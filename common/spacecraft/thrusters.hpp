#pragma once
// Per-axis ± thruster couples with pulse-width modulation inside each control cycle (docs/design.md §5, §9).
// A couple on axis i delivers τ_max,i = F · L_i while it fires; pulses start at the cycle start and last
// t_on,i = |τ_cmd,i| / τ_max,i × cycle, capped at the cycle and dropped when shorter than the minimum
// on-time (a valve cannot open for less). Propellant follows the actual on-times: the couple of effective
// arm L_i consumes F / (Isp g0) while it fires, which is the docs/design.md §5 law ṁ = Σ |τ_i| / (L_i Isp g0)
// evaluated on the torque the body really feels.
#include "spacecraft/scalar_types.hpp"
#include "spacecraft/spacecraft_model.hpp"

namespace gnc::spacecraft {

struct ThrusterFiring {
  Vec3 on_time_s = Vec3::Zero();   // from the cycle start, per axis
  Vec3 direction = Vec3::Zero();   // −1, 0 or +1 per axis
};

// Throws std::invalid_argument for a non-finite command, a non-positive cycle, or a cycle shorter than the
// minimum on-time (no pulse could ever fire inside it: use a lower control rate).
ThrusterFiring pulse_width_modulate(const Vec3& tau_cmd_B, const Vec3& tau_max_B, double cycle_s,
                                    double min_on_time_s);

// Torque on the body `since_start_s` after the cycle start.
Vec3 firing_torque_B(const ThrusterFiring& firing, const Vec3& tau_max_B, double since_start_s);

// Mean thruster torque over the cycle, Σ_i direction_i τ_max,i t_on,i / cycle.
Vec3 cycle_average_torque_B(const ThrusterFiring& firing, const Vec3& tau_max_B, double cycle_s);

// Propellant of the firing: Σ_i F t_on,i / (Isp g0).
double firing_propellant_kg(const ThrusterFiring& firing, const SpacecraftModel& model);

// Ideal (continuous, unquantised) propellant rate of a torque: Σ_i |τ_i| / (L_i Isp g0) — the planners' L1
// cost. The OPM writes it as weights on u⁺ + u⁻ (propellant_per_torque_impulse_kg_per_nms).
double ideal_propellant_rate_kg_per_s(const Vec3& tau_B, const SpacecraftModel& model);

}  // namespace gnc::spacecraft
