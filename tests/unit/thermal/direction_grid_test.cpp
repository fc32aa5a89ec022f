#include <gtest/gtest.h>

#include <random>

#include "thermal/direction_grid.hpp"

using namespace gnc;

TEST(DirectionGrid, CoversTheSphereAtUnderOneDegree) {
  const auto& grid = thermal::DirectionGrid::standard();
  EXPECT_LE(math::rad_to_deg(grid.ring_spacing_rad()), 1.0);
  // Every direction has a cell centre within 1° and a sub-direction within ~0.25° (spacing ≤ 1°, refined 5×).
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  double worst_cell = 0.0, worst_sub = 0.0;
  for (int i = 0; i < 300; ++i) {
    const math::Vec3 d = math::Vec3(g(rng), g(rng), g(rng)).normalized();
    double best_cell = 10.0, best_sub = 10.0;
    grid.for_each_cell_within(d, math::deg_to_rad(1.5), [&](std::size_t cell, double) {
      best_cell = std::min(best_cell, math::angle_between_rad(d, grid.cell_centre(cell)));
      for (int s = 0; s < thermal::DirectionGrid::kSubPerCell; ++s)
        best_sub = std::min(best_sub, math::angle_between_rad(d, grid.direction(cell, s)));
    });
    worst_cell = std::max(worst_cell, best_cell);
    worst_sub = std::max(worst_sub, best_sub);
  }
  EXPECT_LT(math::rad_to_deg(worst_cell), 1.0);
  EXPECT_LT(math::rad_to_deg(worst_sub), 0.25);
}

TEST(DirectionGrid, CellSearchFindsExactlyTheCellsInTheCap) {
  const auto& grid = thermal::DirectionGrid::standard();
  std::mt19937 rng(9);
  std::normal_distribution<double> g;
  for (int i = 0; i < 20; ++i) {
    math::Vec3 s = math::Vec3(g(rng), g(rng), g(rng)).normalized();
    if (i == 0) s = math::Vec3::UnitZ();  // the pole
    const double radius = math::deg_to_rad(17.0);
    std::size_t found = 0;
    grid.for_each_cell_within(s, radius, [&](std::size_t, double) { ++found; });
    std::size_t brute = 0;
    for (std::size_t c = 0; c < grid.cell_count(); ++c) brute += grid.cell_centre(c).dot(s) >= std::cos(radius);
    EXPECT_EQ(found, brute);
  }
}
