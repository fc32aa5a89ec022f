#include "rendezvous/case_types.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace gnc::rendezvous {

std::string_view row_name(int row) {
  static constexpr std::array<std::string_view, 6> kNames{"n_dr", "dv_r", "dv_tau", "n_dtau", "n_dz", "dv_z"};
  if (row < 0 || row >= kAllRows) throw std::invalid_argument("row index out of range");
  return kNames[static_cast<std::size_t>(row)];
}

bool Components::has(Axis axis) const {
  switch (axis) {
    case Axis::tangential: return tangential;
    case Axis::radial: return radial;
    case Axis::lateral: return lateral;
  }
  return false;
}

Components parse_components(std::string_view text) {
  Components c{false, false, false};
  if (text.empty()) throw std::invalid_argument("components must be a non-empty combination of T, N, W");
  for (char ch : text) {
    bool* flag = nullptr;
    switch (std::toupper(static_cast<unsigned char>(ch))) {
      case 'T': flag = &c.tangential; break;
      case 'N': flag = &c.radial; break;
      case 'W': flag = &c.lateral; break;
      default:
        throw std::invalid_argument("components \"" + std::string(text) + "\": only the letters T, N, W are allowed");
    }
    if (*flag) throw std::invalid_argument("components \"" + std::string(text) + "\": a letter is repeated");
    *flag = true;
  }
  return c;
}

std::string to_string(const Components& components) {
  std::string s;
  if (components.tangential) s += 'T';
  if (components.radial) s += 'N';
  if (components.lateral) s += 'W';
  return s;
}

double Maneuver::component(Axis axis) const {
  switch (axis) {
    case Axis::tangential: return t_mps;
    case Axis::radial: return n_mps;
    case Axis::lateral: return w_mps;
  }
  return 0.0;
}

double Maneuver::dv_mps() const { return std::sqrt(t_mps * t_mps + n_mps * n_mps + w_mps * w_mps); }

double Strategy::total_dv_mps() const {
  double f = 0.0;
  for (const auto& m : maneuvers) f += m.dv_mps();
  return f;
}

double Strategy::max_burn_mps() const {
  double largest = 0.0;
  for (const auto& m : maneuvers) largest = std::max(largest, m.dv_mps());
  return largest;
}

void validate_deviation(const DeviationVector& b) {
  if (b.size() != kCoplanarRows && b.size() != kAllRows) {
    throw std::invalid_argument("deviation vector B must have 4 (coplanar) or 6 components, got " +
                                std::to_string(b.size()));
  }
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    if (!std::isfinite(b[i])) {
      throw std::invalid_argument("deviation vector B component " + std::string(row_name(int(i))) + " is not finite");
    }
  }
}

void validate_psi(double psi_rad, std::string_view what) {
  if (!std::isfinite(psi_rad)) throw std::invalid_argument(std::string(what) + ": time-to-go psi is not finite");
  if (psi_rad < 0.0) {
    throw std::invalid_argument(std::string(what) + ": time-to-go psi must be >= 0 (impulses before rendezvous), got " +
                                std::to_string(psi_rad));
  }
}

void validate_strategy(const Strategy& strategy) {
  for (const auto& m : strategy.maneuvers) {
    validate_psi(m.psi_rad, "maneuver");
    if (!std::isfinite(m.t_mps) || !std::isfinite(m.n_mps) || !std::isfinite(m.w_mps)) {
      throw std::invalid_argument("maneuver components must be finite");
    }
  }
}

Strategy normalized(Strategy strategy, double merge_tolerance_rad) {
  auto& ms = strategy.maneuvers;
  std::stable_sort(ms.begin(), ms.end(), [](const Maneuver& a, const Maneuver& b) { return a.psi_rad > b.psi_rad; });
  std::vector<Maneuver> merged;
  merged.reserve(ms.size());
  for (const auto& m : ms) {
    if (!merged.empty() && std::abs(merged.back().psi_rad - m.psi_rad) < merge_tolerance_rad) {
      merged.back().t_mps += m.t_mps;
      merged.back().n_mps += m.n_mps;
      merged.back().w_mps += m.w_mps;
    } else {
      merged.push_back(m);
    }
  }
  ms = std::move(merged);
  return strategy;
}

}  // namespace gnc::rendezvous
