#include "rendezvous/bounds.hpp"

#include <algorithm>
#include <cmath>

namespace gnc::rendezvous {

LowerBound lower_bound(const DeviationVector& b) {
  validate_deviation(b);
  LowerBound lb;
  lb.delta_a_mps = std::abs(b[0] + b[2]);
  lb.eccentricity_mps = 0.5 * std::hypot(b[0] + 2.0 * b[2], b[1]);
  lb.out_of_plane_mps = b.size() == kAllRows ? std::hypot(b[4], b[5]) : 0.0;
  lb.total_mps = std::hypot(std::max(lb.delta_a_mps, lb.eccentricity_mps), lb.out_of_plane_mps);
  return lb;
}

}  // namespace gnc::rendezvous
