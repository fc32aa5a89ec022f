#include "thermal/direction_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gnc::thermal {

DirectionGrid::DirectionGrid(double ring_spacing_deg) : spacing_rad_(math::deg_to_rad(ring_spacing_deg)) {
  if (!(ring_spacing_deg > 0.01 && ring_spacing_deg <= 1.0))
    throw std::invalid_argument("direction grid spacing must be within (0.01, 1] deg");
  const int ring_count = static_cast<int>(std::ceil(math::kPi / spacing_rad_ - 1e-9));
  const double dlat = math::kPi / ring_count;  // exact tiling of [−90°, 90°]
  spacing_rad_ = dlat;
  rings_.reserve(ring_count);
  for (int r = 0; r < ring_count; ++r) {
    Ring ring{};
    ring.lat_rad = -math::kPi / 2.0 + (r + 0.5) * dlat;
    ring.sin_lat = std::sin(ring.lat_rad);
    ring.cos_lat = std::cos(ring.lat_rad);
    ring.cells = std::max(1, static_cast<int>(std::ceil(math::kTwoPi * ring.cos_lat / dlat - 1e-9)));
    ring.lon_step_rad = math::kTwoPi / ring.cells;
    ring.first_cell = cell_lat_ring_.size();
    for (int a = 0; a < kSubPerSide; ++a) {
      const double offset = (a - kSubPerSide / 2) / static_cast<double>(kSubPerSide);
      ring.sub_sin_lat[a] = std::sin(ring.lat_rad + offset * dlat);
      ring.sub_cos_lat[a] = std::cos(ring.lat_rad + offset * dlat);
      ring.sub_cos_dlon[a] = std::cos(offset * ring.lon_step_rad);
      ring.sub_sin_dlon[a] = std::sin(offset * ring.lon_step_rad);
    }
    for (int j = 0; j < ring.cells; ++j) {
      const double lon = (j + 0.5) * ring.lon_step_rad;
      cell_lat_ring_.push_back(static_cast<std::uint32_t>(r));
      cos_lon_.push_back(std::cos(lon));
      sin_lon_.push_back(std::sin(lon));
      centre_.emplace_back(ring.cos_lat * std::cos(lon), ring.cos_lat * std::sin(lon), ring.sin_lat);
    }
    rings_.push_back(ring);
  }
  // The corner sub-directions are the farthest from the centre; take the largest over all cells (+ margin so
  // that the triangle-inequality classifications in the metrics never disagree with an exact test).
  for (std::size_t cell = 0; cell < cell_count(); cell += 1) {
    const Ring& ring = rings_[cell_lat_ring_[cell]];
    if (cell != ring.first_cell) continue;  // all cells of a ring have the same geometry
    for (int sub = 0; sub < kSubPerCell; ++sub)
      max_sub_offset_rad_ = std::max(max_sub_offset_rad_, math::angle_between_rad(centre_[cell], direction(cell, sub)));
  }
  max_sub_offset_rad_ += 1e-9;
}

const DirectionGrid& DirectionGrid::standard() {
  static const DirectionGrid grid(0.9);
  return grid;
}

math::Vec3 DirectionGrid::direction(std::size_t cell, int sub) const {
  const Ring& ring = rings_[cell_lat_ring_[cell]];
  const int a = sub / kSubPerSide, b = sub % kSubPerSide;
  const double cos_lon = cos_lon_[cell] * ring.sub_cos_dlon[b] - sin_lon_[cell] * ring.sub_sin_dlon[b];
  const double sin_lon = sin_lon_[cell] * ring.sub_cos_dlon[b] + cos_lon_[cell] * ring.sub_sin_dlon[b];
  return {ring.sub_cos_lat[a] * cos_lon, ring.sub_cos_lat[a] * sin_lon, ring.sub_sin_lat[a]};
}

double DirectionGrid::sub_dot(std::size_t cell, int sub, const math::Vec3& s) const {
  return direction(cell, sub).dot(s);
}

void DirectionGrid::for_each_cell_within(const math::Vec3& s, double radius_rad,
                                         const std::function<void(std::size_t, double)>& visit) const {
  const double cos_radius = std::cos(radius_rad);
  const double lat_s = std::asin(std::clamp(s.z(), -1.0, 1.0));
  const double lon_s = std::atan2(s.y(), s.x());
  const double cos_lat_s = std::cos(lat_s), sin_lat_s = std::sin(lat_s);
  const int ring_count = static_cast<int>(rings_.size());
  const int r_lo = std::max(0, static_cast<int>(std::floor((lat_s - radius_rad + math::kPi / 2.0) / spacing_rad_ - 0.5)) - 1);
  const int r_hi = std::min(ring_count - 1,
                            static_cast<int>(std::ceil((lat_s + radius_rad + math::kPi / 2.0) / spacing_rad_ - 0.5)) + 1);
  for (int r = r_lo; r <= r_hi; ++r) {
    const Ring& ring = rings_[r];
    const double denom = ring.cos_lat * cos_lat_s;
    int j_first = 0, j_count = ring.cells;  // candidate range (mod ring.cells)
    if (denom > 1e-12) {
      const double c = (cos_radius - ring.sin_lat * sin_lat_s) / denom;
      if (c > 1.0 + 1e-12) continue;
      if (c > -1.0) {
        const double half_width = std::acos(std::min(1.0, c));
        const int lo = static_cast<int>(std::floor((lon_s - half_width) / ring.lon_step_rad - 0.5)) - 1;
        const int hi = static_cast<int>(std::ceil((lon_s + half_width) / ring.lon_step_rad - 0.5)) + 1;
        if (hi - lo + 1 < ring.cells) {
          j_first = lo;
          j_count = hi - lo + 1;
        }
      }
    }
    for (int k = 0; k < j_count; ++k) {
      int j = (j_first + k) % ring.cells;
      if (j < 0) j += ring.cells;
      const std::size_t cell = ring.first_cell + static_cast<std::size_t>(j);
      const double dot = centre_[cell].dot(s);
      if (dot >= cos_radius) visit(cell, dot);
    }
  }
}

}  // namespace gnc::thermal
