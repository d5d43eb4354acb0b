// geom: fixed-radius neighbour search over points in O(n) with a uniform hash grid whose cell is
// the query radius, so every neighbour lies in the 3x3 cells around a point. Neighbours are the
// points whose centres are strictly within the radius, self excluded, nearest first.
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace starling {

class NeighbourGrid {
 public:
  // Indexes points with cell size radius_m (> 0). Keeps no reference to points after build.
  void build(std::span<const Vec2> points, double radius_m);
  // Indices of points strictly within radius_m of points[i], self excluded, nearest first.
  void neighbours_within(int i, std::vector<int>& out) const;
  // Indices of points strictly within radius of p (any radius <= the build radius... or larger:
  // cells are widened as needed), nearest first.
  void points_within(const Vec2& p, double radius_m, std::vector<int>& out, int exclude = -1) const;
  // CSR lists for every point: offsets has n+1 entries.
  void all_neighbours(std::vector<int>& offsets, std::vector<int>& indices) const;

 private:
  static std::int64_t key(std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffff); }
  std::int64_t cell_of(double v) const;
  double radius_m_ = 1.0;
  std::vector<Vec2> points_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
  mutable std::vector<std::pair<double, int>> scratch_;
};

}  // namespace starling
