// Boxes, rays, polygons and the neighbour grid against hand-computed answers and brute force.
#include "geom/geometry.hpp"
#include "geom/neighbour_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace starling {
namespace {

TEST(Geometry, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-12);
}

TEST(Geometry, BoxOverlapSeparatingAxis) {
  const Box a{Vec2(0, 0), 0.0, 2.0, 1.0};
  EXPECT_TRUE(boxes_overlap(a, Box{Vec2(3.9, 0), 0.0, 2.0, 1.0}));   // 0.1 m overlap
  EXPECT_FALSE(boxes_overlap(a, Box{Vec2(4.1, 0), 0.0, 2.0, 1.0}));  // 0.1 m gap
  EXPECT_FALSE(boxes_overlap(a, Box{Vec2(4.0, 0), 0.0, 2.0, 1.0}));  // touching does not count
  // Rotated 45 degrees: its corner reaches sqrt(2)*1 = 1.414 m towards a.
  EXPECT_TRUE(boxes_overlap(a, Box{Vec2(3.3, 0), kPi / 4, 1.0, 1.0}));
  EXPECT_FALSE(boxes_overlap(a, Box{Vec2(3.5, 0), kPi / 4, 1.0, 1.0}));
  // Diagonal neighbours whose bounding circles overlap but boxes do not.
  EXPECT_FALSE(boxes_overlap(a, Box{Vec2(3.5, 2.5), 0.0, 2.0, 1.0}));
}

TEST(Geometry, RayBoxDistances) {
  const Box b{Vec2(10, 0), 0.0, 2.0, 1.0};
  EXPECT_NEAR(*ray_box_distance(Vec2(0, 0), Vec2(1, 0), b, 40), 8.0, 1e-12);
  EXPECT_FALSE(ray_box_distance(Vec2(0, 0), Vec2(-1, 0), b, 40).has_value());
  EXPECT_FALSE(ray_box_distance(Vec2(0, 0), Vec2(1, 0), b, 7.9).has_value());
  // Towards the box corner region at 45 degrees from (8, -3): hits the bottom face y = -1 at x = 10.
  const Vec2 d = Vec2(1, 1).normalized();
  EXPECT_NEAR(*ray_box_distance(Vec2(8, -3), d, b, 40), 2.0 * std::sqrt(2.0), 1e-12);
  // Rotated box: a 90-degree box of half length 2 seen from below at x = 10: face at y = -1.
  const Box r{Vec2(10, 5), kPi / 2, 2.0, 1.0};
  EXPECT_NEAR(*ray_box_distance(Vec2(10, 0), Vec2(0, 1), r, 40), 3.0, 1e-12);
  EXPECT_NEAR(*ray_box_distance(Vec2(10, 5), Vec2(0, 1), r, 40), 0.0, 1e-12);  // starts inside
}

TEST(Geometry, PointInPolygonAndSegmentDistance) {
  const std::vector<Vec2> square = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_TRUE(point_in_polygon(Vec2(1, 1), square));
  EXPECT_FALSE(point_in_polygon(Vec2(5, 1), square));
  const std::vector<Vec2> ell = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};  // concave
  EXPECT_FALSE(point_in_polygon(Vec2(3, 3), ell));
  EXPECT_TRUE(point_in_polygon(Vec2(0.5, 3), ell));
  EXPECT_NEAR(squared_distance_to_segment(Vec2(2, 3), Vec2(0, 0), Vec2(4, 0)), 9.0, 1e-12);
  EXPECT_NEAR(squared_distance_to_segment(Vec2(7, 4), Vec2(0, 0), Vec2(4, 0)), 25.0, 1e-12);
}

std::vector<int> brute_force(const std::vector<Vec2>& pts, int i, double r) {
  std::vector<std::pair<double, int>> found;
  for (int j = 0; j < static_cast<int>(pts.size()); ++j) {
    const double d2 = (pts[j] - pts[i]).squaredNorm();
    if (j != i && d2 < r * r) found.emplace_back(d2, j);
  }
  std::sort(found.begin(), found.end());
  std::vector<int> out;
  for (auto& f : found) out.push_back(f.second);
  return out;
}

TEST(NeighbourGrid, EqualsBruteForceOnRandomLayouts) {
  std::mt19937_64 rng(42);
  NeighbourGrid grid;
  std::vector<int> got;
  for (int layout = 0; layout < 50; ++layout) {
    std::uniform_real_distribution<double> u(-60.0, 60.0);
    const int n = 5 + layout * 6;
    std::vector<Vec2> pts;
    for (int k = 0; k < n; ++k) pts.emplace_back(u(rng), u(rng));
    // Points exactly on the radius (integer coordinates make the distances exact).
    pts.emplace_back(0.0, 0.0);
    pts.emplace_back(10.0, 0.0);
    pts.emplace_back(0.0, -10.0);
    pts.emplace_back(6.0, 8.0);
    const double radius = layout % 2 ? 10.0 : 7.5;
    grid.build(pts, radius);
    for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
      grid.neighbours_within(i, got);
      ASSERT_EQ(got, brute_force(pts, i, radius)) << "layout " << layout << " point " << i;
    }
  }
}

TEST(NeighbourGrid, RadiusBoundaryIsExcluded) {
  const std::vector<Vec2> pts = {{0, 0}, {10, 0}, {6, 8}, {9.999, 0}};
  NeighbourGrid grid;
  grid.build(pts, 10.0);
  std::vector<int> got;
  grid.neighbours_within(0, got);
  EXPECT_EQ(got, std::vector<int>({3}));  // (10,0) and (6,8) are exactly 10 m away
  std::vector<int> offsets, indices;
  grid.all_neighbours(offsets, indices);
  ASSERT_EQ(offsets.size(), 5u);
  EXPECT_EQ(offsets[1] - offsets[0], 1);
}

}  // namespace
}  // namespace starling
