#include "geom/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace starling {

std::int64_t NeighbourGrid::cell_of(double v) const {
  return static_cast<std::int64_t>(std::floor(v / radius_m_));
}

void NeighbourGrid::build(std::span<const Vec2> points, double radius_m) {
  radius_m_ = radius_m;
  points_.assign(points.begin(), points.end());
  for (auto& [k, bucket] : cells_) bucket.clear();
  for (int i = 0; i < static_cast<int>(points_.size()); ++i) {
    cells_[key(cell_of(points_[i].x()), cell_of(points_[i].y()))].push_back(i);
  }
}

void NeighbourGrid::points_within(const Vec2& p, double radius_m, std::vector<int>& out, int exclude) const {
  out.clear();
  scratch_.clear();
  const std::int64_t reach = static_cast<std::int64_t>(std::ceil(radius_m / radius_m_));
  const std::int64_t cx = cell_of(p.x()), cy = cell_of(p.y());
  const double r2 = radius_m * radius_m;
  for (std::int64_t dx = -reach; dx <= reach; ++dx) {
    for (std::int64_t dy = -reach; dy <= reach; ++dy) {
      const auto it = cells_.find(key(cx + dx, cy + dy));
      if (it == cells_.end()) continue;
      for (int j : it->second) {
        if (j == exclude) continue;
        const double d2 = (points_[j] - p).squaredNorm();
        if (d2 < r2) scratch_.emplace_back(d2, j);
      }
    }
  }
  std::sort(scratch_.begin(), scratch_.end());
  for (const auto& [d2, j] : scratch_) out.push_back(j);
}

void NeighbourGrid::neighbours_within(int i, std::vector<int>& out) const {
  points_within(points_[i], radius_m_, out, i);
}

void NeighbourGrid::all_neighbours(std::vector<int>& offsets, std::vector<int>& indices) const {
  offsets.assign(points_.size() + 1, 0);
  indices.clear();
  std::vector<int> one;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    neighbours_within(static_cast<int>(i), one);
    indices.insert(indices.end(), one.begin(), one.end());
    offsets[i + 1] = static_cast<int>(indices.size());
  }
}

}  // namespace starling
