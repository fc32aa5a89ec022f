#pragma once
// Rendezvous case files (JSON, docs/rendezvous-case-format.md). Kept out of gnc_rendezvous: this is the one
// part that reads files (target gnc_rendezvous_case).
#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rendezvous/application_points.hpp"
#include "rendezvous/case_types.hpp"
#include "rendezvous/kappa.hpp"
#include "rendezvous/propagate.hpp"
#include "rendezvous/reference_orbit.hpp"
#include "rendezvous/search.hpp"
#include "rendezvous/split.hpp"
#include "rendezvous/vehicle.hpp"

namespace gnc::rendezvous {

// "<file>: <field>: <message>" — one line.
struct CaseFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class CaseMode { coplanar, coplanar_tn, noncoplanar };
CaseMode parse_case_mode(const std::string& text);  // throws std::invalid_argument
std::string to_string(CaseMode mode);
// Components a point carries by default in each mode: T, TN, T (non-coplanar points name their W).
Components default_point_components(CaseMode mode);
// Components of the constrained optimum by default: T, TN, TW.
Components default_optimum_components(CaseMode mode);

struct SearchSpec {
  double grid_step_rad = 0.0;
  std::vector<OrbitWindow> windows;
};

struct SplitSpec {
  double alpha = 0.5;
  WeightForm form = WeightForm::uniform;
};

inline constexpr double kDefaultMinAltitudeM = 200e3;

struct OptimumSpec {
  double grid_step_rad = 0.0;
  std::optional<double> span_psi_rad;  // uniform grid ψ ∈ [0, span]
  std::vector<OrbitWindow> windows;    // or windows (needs the rendezvous point)
  bool include_points = true;          // add the case's points to the grid
  std::optional<Components> components;
  std::optional<double> cap_per_burn_mps;
  std::optional<double> cap_per_revolution_mps;
  // Lowest chaser altitude of the linear theory from the grid's first point (optimum.hpp); "min_altitude_km":
  // null disables it. Default 200 km: above the altitudes where drag decays a vehicle's orbit within days,
  // and below the lowest altitude of the seed's reference strategies (330–395 km propagated).
  std::optional<double> min_altitude_m = kDefaultMinAltitudeM;
};

struct RendezvousCase {
  std::string name;
  std::string source;  // file name, for messages
  ReferenceOrbit orbit;
  std::optional<RendezvousPoint> rendezvous;
  DeviationVector b;
  CaseMode mode = CaseMode::coplanar;
  KappaMode kappa_mode = KappaMode::zero;
  double kappa_given = 0.0;
  std::vector<ApplicationPoint> points;
  std::optional<Strategy> reference;
  std::optional<double> reference_total_dv_mps;
  std::optional<SearchSpec> search;
  std::optional<SplitSpec> split;
  std::optional<OptimumSpec> optimum;
  Vehicle vehicle{};  // "vehicle": the finite-burn model (vehicle.hpp defaults for missing fields)
  PropagationOptions propagation{};
  bool propagate = true;
};

// Parse a case from JSON; `source` names it in error messages. Throws CaseFileError.
RendezvousCase parse_case(const nlohmann::json& j, const std::string& source);
// Read and parse a case file. Throws CaseFileError (unreadable file, bad JSON, bad field).
RendezvousCase load_case_file(const std::string& path);

// The case's κ (select_kappa with its reference strategy). Throws CaseFileError naming the "kappa" field.
double case_kappa(const RendezvousCase& c);
// The grid of the constrained optimum (uniform span or windows, plus the case's points if asked).
std::vector<GridPoint> optimum_grid(const RendezvousCase& c);
// The search windows as candidate lists.
std::vector<SearchWindow> search_windows(const RendezvousCase& c);

// How many grid points planning `c` would generate (the search windows' candidates plus the optimum's grid), from
// the windows' sizes alone: what a service checks against its budget before it builds any of them. An upper
// bound (points after rendezvous are not subtracted); saturates instead of overflowing.
double grid_point_count(const RendezvousCase& c);

}  // namespace gnc::rendezvous
