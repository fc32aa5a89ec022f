#include "rendezvous/application_points.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "math/units.hpp"

namespace gnc::rendezvous {

using math::kTwoPi;

namespace {
double long_argument(int revolution, double u_rad) { return u_rad + kTwoPi * (revolution - 1); }
}  // namespace

double psi_of(const RendezvousPoint& rdv, int revolution, double u_rad) {
  if (!std::isfinite(u_rad) || !std::isfinite(rdv.u_rad)) {
    throw std::invalid_argument("argument of latitude is not finite");
  }
  const double psi = long_argument(rdv.revolution, rdv.u_rad) - long_argument(revolution, u_rad);
  if (psi < -1e-12) {
    throw std::invalid_argument("application point (revolution " + std::to_string(revolution) +
                                ") lies after the rendezvous point");
  }
  return std::max(psi, 0.0);
}

int revolution_of(const RendezvousPoint& rdv, double psi_rad) {
  validate_psi(psi_rad, "revolution_of");
  const double l = long_argument(rdv.revolution, rdv.u_rad) - psi_rad;
  return int(std::floor(l / kTwoPi + 1e-12)) + 1;
}

double u_of(const RendezvousPoint& rdv, double psi_rad) {
  validate_psi(psi_rad, "u_of");
  const double l = long_argument(rdv.revolution, rdv.u_rad) - psi_rad;
  return math::wrap_two_pi(l);
}

std::vector<GridPoint> window_grid(const RendezvousPoint& rdv, const OrbitWindow& window, double step_rad) {
  if (!std::isfinite(step_rad) || step_rad <= 0.0) throw std::invalid_argument("grid step must be positive");
  if (window.revolution_last < window.revolution_first) {
    throw std::invalid_argument("window: last revolution before first revolution");
  }
  if (!std::isfinite(window.u_from_rad) || !std::isfinite(window.u_to_rad) || window.u_from_rad < 0.0 ||
      window.u_to_rad > kTwoPi + 1e-12 || window.u_to_rad < window.u_from_rad) {
    throw std::invalid_argument("window: need 0 <= u_from <= u_to <= 360 deg");
  }
  if (window.components.count() == 0) throw std::invalid_argument("window has no components");
  const long per_rev = long(std::floor((window.u_to_rad - window.u_from_rad) / step_rad + 1e-9)) + 1;
  const long revs = long(window.revolution_last) - window.revolution_first + 1;
  if (per_rev * revs > 50'000'000L) throw std::invalid_argument("window grid has too many points");
  std::vector<GridPoint> out;
  const double l_rdv = long_argument(rdv.revolution, rdv.u_rad);
  for (int rev = window.revolution_first; rev <= window.revolution_last; ++rev) {
    for (long k = 0; k < per_rev; ++k) {
      const double u = window.u_from_rad + double(k) * step_rad;
      const double psi = l_rdv - long_argument(rev, u);
      if (psi >= 0.0) out.push_back({psi, rev});
    }
  }
  if (out.empty()) {
    throw std::invalid_argument("window (revolutions " + std::to_string(window.revolution_first) + "-" +
                                std::to_string(window.revolution_last) +
                                ") has no admissible point before rendezvous");
  }
  std::sort(out.begin(), out.end(), [](const GridPoint& a, const GridPoint& b) { return a.psi_rad > b.psi_rad; });
  return out;
}

std::vector<GridPoint> uniform_grid(const RendezvousPoint& rdv, double psi_max_rad, double step_rad) {
  validate_psi(psi_max_rad, "grid");
  if (!std::isfinite(step_rad) || step_rad <= 0.0) throw std::invalid_argument("grid step must be positive");
  // Aligned so that the argument of latitude of every point is a multiple of the step (ψ ≡ L_RDV mod step),
  // with the rendezvous point itself (ψ = 0, a terminal impulse) included.
  const double offset = std::fmod(long_argument(rdv.revolution, rdv.u_rad), step_rad);
  const long count = psi_max_rad >= offset ? long(std::floor((psi_max_rad - offset) / step_rad + 1e-9)) + 1 : 0;
  if (count > 50'000'000L) throw std::invalid_argument("grid has too many points");
  std::vector<GridPoint> out;
  out.reserve(std::size_t(count) + 1);
  for (long k = count - 1; k >= 0; --k) {
    const double psi = offset + double(k) * step_rad;
    out.push_back({psi, revolution_of(rdv, psi)});
  }
  if (out.empty() || out.back().psi_rad > 1e-12) out.push_back({0.0, rdv.revolution});
  return out;
}

}  // namespace gnc::rendezvous
