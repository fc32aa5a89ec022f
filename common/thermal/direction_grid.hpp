#pragma once
// Two-level grid of body-fixed directions for the cone-dwell maximum (docs/design.md §6 item 3).
// Level 1: iso-latitude rings every `ring_spacing_deg` with ⌈360° cos φ / spacing⌉ cells each (spacing ≤ 1°).
// Level 2: each cell is refined into kSubPerSide × kSubPerSide sub-directions (its centre included), so the
// maximum is evaluated ~5× finer than the cells everywhere, not only around one best cell.
// Directions are identified by a global index g = cell · kSubPerCell + sub.
#include <cstdint>
#include <functional>
#include <vector>

#include "math/rotation.hpp"

namespace gnc::thermal {

class DirectionGrid {
 public:
  static constexpr int kSubPerSide = 5;
  static constexpr int kSubPerCell = kSubPerSide * kSubPerSide;
  static constexpr int kCentreSub = kSubPerCell / 2;

  explicit DirectionGrid(double ring_spacing_deg = 0.9);
  // The grid every SSV evaluation uses unless told otherwise (built once, thread-safe).
  static const DirectionGrid& standard();

  std::size_t cell_count() const { return cell_lat_ring_.size(); }
  std::size_t direction_count() const { return cell_count() * kSubPerCell; }
  double ring_spacing_rad() const { return spacing_rad_; }
  // Largest angle between a cell centre and any of its sub-directions (+ a rounding margin), over all cells.
  double max_sub_offset_rad() const { return max_sub_offset_rad_; }

  const math::Vec3& cell_centre(std::size_t cell) const { return centre_[cell]; }
  math::Vec3 direction(std::size_t cell, int sub) const;
  // s · direction(cell, sub) for a unit s, computed the same way everywhere it is needed.
  double sub_dot(std::size_t cell, int sub, const math::Vec3& s) const;

  // Calls visit(cell, centre·s) for every cell whose centre is within `radius_rad` of unit vector s
  // (cos(angle) >= cos(radius_rad), tested exactly on each candidate).
  void for_each_cell_within(const math::Vec3& s, double radius_rad,
                            const std::function<void(std::size_t, double)>& visit) const;

 private:
  struct Ring {
    double lat_rad;
    double sin_lat, cos_lat;
    std::size_t first_cell;
    int cells;
    double lon_step_rad;
    double sub_sin_lat[kSubPerSide], sub_cos_lat[kSubPerSide];
    double sub_cos_dlon[kSubPerSide], sub_sin_dlon[kSubPerSide];
  };

  double spacing_rad_;
  double max_sub_offset_rad_ = 0.0;
  std::vector<Ring> rings_;
  std::vector<std::uint32_t> cell_lat_ring_;
  std::vector<math::Vec3> centre_;
  std::vector<double> cos_lon_, sin_lon_;
};

}  // namespace gnc::thermal
