// geom: planar geometry the environment and the drivers need, with no simulator in sight:
// oriented boxes and their overlap (separating axis), rays against boxes (LiDAR), point in
// polygon, distance to segments, and angle helpers. Pure functions on value types.
#pragma once

#include "core/types.hpp"

#include <array>
#include <optional>
#include <span>

namespace starling {

inline constexpr double kPi = 3.14159265358979323846;

// Wraps an angle to (-pi, pi].
double wrap_angle(double rad);

// An oriented rectangle: centre, unit heading, half extents along and across the heading.
struct Box {
  Vec2 centre = Vec2::Zero();
  double heading_rad = 0.0;
  double half_length_m = 0.0;
  double half_width_m = 0.0;

  Vec2 axis() const;                  // unit vector along the heading
  std::array<Vec2, 4> corners() const;  // front-left, front-right, rear-right, rear-left
  double bounding_radius() const;     // half diagonal
};

// True when the two boxes' interiors intersect (touching edges do not count).
bool boxes_overlap(const Box& a, const Box& b);

// Distance along the ray origin + t * dir (dir a unit vector) to the first hit of the box, or
// nullopt when the ray misses it within max_range. A ray starting inside the box hits at 0.
std::optional<double> ray_box_distance(const Vec2& origin, const Vec2& dir, const Box& box, double max_range);

// Point in a simple polygon (even-odd rule); the polygon may be open or closed.
bool point_in_polygon(const Vec2& p, std::span<const Vec2> polygon);

// Squared distance from p to segment ab.
double squared_distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace starling
