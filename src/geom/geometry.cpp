#include "geom/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace starling {

double wrap_angle(double rad) {
  double a = std::fmod(rad + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

Vec2 Box::axis() const { return {std::cos(heading_rad), std::sin(heading_rad)}; }

std::array<Vec2, 4> Box::corners() const {
  const Vec2 f = axis() * half_length_m;
  const Vec2 l = Vec2(-axis().y(), axis().x()) * half_width_m;
  return {centre + f + l, centre + f - l, centre - f - l, centre - f + l};
}

double Box::bounding_radius() const { return std::hypot(half_length_m, half_width_m); }

namespace {
// Half the projected extent of box b on unit axis n.
double projected_radius(const Box& b, const Vec2& u, const Vec2& n) {
  const Vec2 v(-u.y(), u.x());
  return b.half_length_m * std::abs(u.dot(n)) + b.half_width_m * std::abs(v.dot(n));
}
}  // namespace

bool boxes_overlap(const Box& a, const Box& b) {
  const Vec2 d = b.centre - a.centre;
  const double reach = a.bounding_radius() + b.bounding_radius();
  if (d.squaredNorm() >= reach * reach) return false;
  const Vec2 ua = a.axis(), ub = b.axis();
  const std::array<Vec2, 4> axes = {ua, Vec2(-ua.y(), ua.x()), ub, Vec2(-ub.y(), ub.x())};
  for (const Vec2& n : axes) {
    if (std::abs(d.dot(n)) >= projected_radius(a, ua, n) + projected_radius(b, ub, n)) return false;
  }
  return true;
}

std::optional<double> ray_box_distance(const Vec2& origin, const Vec2& dir, const Box& box, double max_range) {
  // Slab test in the box frame.
  const Vec2 u = box.axis();
  const Vec2 v(-u.y(), u.x());
  const Vec2 rel = origin - box.centre;
  const double o[2] = {rel.dot(u), rel.dot(v)};
  const double dd[2] = {dir.dot(u), dir.dot(v)};
  const double half[2] = {box.half_length_m, box.half_width_m};
  double t_min = 0.0, t_max = max_range;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(dd[k]) < 1e-12) {
      if (std::abs(o[k]) > half[k]) return std::nullopt;
      continue;
    }
    double t1 = (-half[k] - o[k]) / dd[k];
    double t2 = (half[k] - o[k]) / dd[k];
    if (t1 > t2) std::swap(t1, t2);
    t_min = std::max(t_min, t1);
    t_max = std::min(t_max, t2);
    if (t_min > t_max) return std::nullopt;
  }
  return t_min;
}

bool point_in_polygon(const Vec2& p, std::span<const Vec2> polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

double squared_distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).squaredNorm();
}

}  // namespace starling
