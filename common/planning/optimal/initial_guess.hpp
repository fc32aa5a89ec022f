#pragma once
// Initial guesses of the OPM (docs/design.md §8 multi-start): any attitude path q_B_L(t) becomes a primal point — q_B_I
// on the grid (sign-continuous from the fixed q_0), w_B and ẇ_B by central differences of the path (a guess,
// not a derivative of the NLP), controls by inverse dynamics split into u⁺/u⁻. Paths offered: the eigenaxis
// both ways round, and the eigenaxis with a roll or pitch excursion A sin(π τ) (perturbed starts).
#include <functional>
#include <string>
#include <vector>

#include "planning/optimal/attitude_nlp.hpp"

namespace gnc::planning::optimal {

class OptimalPlan;

using AttitudePath = std::function<math::Quat(double t_s)>;  // q_B_L(t)

struct NamedStart {
  std::string name;  // e.g. "eigenaxis-short", "eigenaxis-long+roll20"
  bool long_way = false;
  AttitudePath path;
};

std::vector<NamedStart> standard_starts(const Transcription& tr, const ephem::EphemerisModel& ephemeris);

// Primal OPM point along a path (13 variables per point).
std::vector<double> guess_from_path(const Transcription& tr, const ephem::EphemerisModel& ephemeris,
                                    const AttitudePath& path);

// TCOPM primal point from an OPM solution on the same grid: the OPM variables, ρ̂ = |ŵ × s_B| and S its
// Hermite–Simpson integral.
std::vector<double> lift_to_tcopm(const Transcription& opm, const std::vector<double>& x_opm, const Transcription& tcopm);

// Primal point on `tr`'s grid from a solved plan (possibly on another grid): its interpolated states and
// controls; for a TCOPM grid ρ̂ = |ŵ × s_B| and S integrated (the mesh check's and re-gridding's start).
std::vector<double> guess_from_plan(const Transcription& tr, const OptimalPlan& plan);

// Smallest S(t_b) − S(t_a) over the windows for a TCOPM point (rad).
double min_window_angle_rad(const AttitudeNlp& nlp, const std::vector<SunlitWindow>& windows, const double* x);

}  // namespace gnc::planning::optimal
