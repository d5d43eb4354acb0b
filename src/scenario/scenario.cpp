// scenario: validating a manifest against its net and precomputing slots, routes and the
// drivable area.
#include "scenario/scenario.hpp"

#include "core/errors.hpp"
#include "geom/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <sstream>

namespace starling {
namespace {

// Arc-length helpers on a polyline.
std::vector<double> cumulative_length(const std::vector<Vec2>& pts) {
  std::vector<double> s(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i) s[i] = s[i - 1] + (pts[i] - pts[i - 1]).norm();
  return s;
}

void point_on_polyline(const std::vector<Vec2>& pts, const std::vector<double>& s, double at, Vec2& p, double& heading) {
  at = std::clamp(at, 0.0, s.back());
  std::size_t i = 1;
  while (i + 1 < pts.size() && s[i] < at) ++i;
  const double seg = s[i] - s[i - 1];
  const double t = seg > 0 ? (at - s[i - 1]) / seg : 0.0;
  p = pts[i - 1] + t * (pts[i] - pts[i - 1]);
  const Vec2 d = pts[i] - pts[i - 1];
  heading = std::atan2(d.y(), d.x());
}

}  // namespace

Vec2 RouteLine::point_at(double s) const {
  Vec2 p;
  double h;
  point_on_polyline(points, s_m, s, p, h);
  return p;
}

double RouteLine::tangent_at(double s) const {
  Vec2 p;
  double h;
  point_on_polyline(points, s_m, s, p, h);
  return h;
}

// ---- drivable area --------------------------------------------------------------------------

std::int64_t DrivableArea::key(const Vec2& p) const {
  const auto cx = static_cast<std::int64_t>(std::floor(p.x() / cell_m_));
  const auto cy = static_cast<std::int64_t>(std::floor(p.y() / cell_m_));
  return (cx << 32) ^ (cy & 0xffffffff);
}

void DrivableArea::build(const NetGeometry& net, double cell_m) {
  cell_m_ = cell_m;
  capsules_.clear();
  polygons_.clear();
  cells_.clear();
  const auto add_bbox = [&](Vec2 lo, Vec2 hi, int id) {
    const auto x0 = static_cast<std::int64_t>(std::floor(lo.x() / cell_m_));
    const auto x1 = static_cast<std::int64_t>(std::floor(hi.x() / cell_m_));
    const auto y0 = static_cast<std::int64_t>(std::floor(lo.y() / cell_m_));
    const auto y1 = static_cast<std::int64_t>(std::floor(hi.y() / cell_m_));
    for (auto x = x0; x <= x1; ++x)
      for (auto y = y0; y <= y1; ++y) cells_[(x << 32) ^ (y & 0xffffffff)].push_back(id);
  };
  for (const LaneGeometry& lane : net.lanes) {
    const double r = 0.5 * lane.width_m;
    for (std::size_t i = 1; i < lane.shape.size(); ++i) {
      const Vec2 a = lane.shape[i - 1], b = lane.shape[i];
      const int id = static_cast<int>(capsules_.size());
      capsules_.push_back({a, b, r * r, static_cast<int>(&lane - net.lanes.data()), lane.internal});
      add_bbox(a.cwiseMin(b) - Vec2(r, r), a.cwiseMax(b) + Vec2(r, r), id);
    }
  }
  const auto add_polygon = [&](std::vector<Vec2> poly) {
    const int id = -1 - static_cast<int>(polygons_.size());
    Vec2 lo = poly[0], hi = poly[0];
    for (const Vec2& p : poly) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    polygons_.push_back(std::move(poly));
    add_bbox(lo, hi, id);
  };
  for (const auto& poly : net.junction_shapes) add_polygon(poly);
  junction_count_ = polygons_.size();
  // The strips between lane i and lane i + 1 of every normal edge (see the class comment).
  std::map<std::pair<std::string, int>, const LaneGeometry*> by_index;
  for (const LaneGeometry& lane : net.lanes) {
    if (!lane.internal && lane.shape.size() >= 2) by_index[{lane.edge_id, lane.index}] = &lane;
  }
  for (const auto& [key, right] : by_index) {
    const auto it = by_index.find({key.first, key.second + 1});
    if (it == by_index.end()) continue;
    const std::vector<Vec2>& a = right->shape;
    const std::vector<Vec2>& b = it->second->shape;
    if (a.size() == b.size()) {
      // Each quad reaches 1 mm past its segment's ends along both lanes, so consecutive quads
      // overlap: a point on their shared side is inside one of them whatever the rounding.
      const auto past = [](const Vec2& from, const Vec2& to) {
        const Vec2 d = to - from;
        const double n = d.norm();
        return n > 0 ? Vec2(to + (1e-3 / n) * d) : to;
      };
      for (std::size_t i = 1; i < a.size(); ++i) {
        add_polygon({past(a[i], a[i - 1]), past(a[i - 1], a[i]), past(b[i - 1], b[i]), past(b[i], b[i - 1])});
      }
    } else {
      std::vector<Vec2> band(a.begin(), a.end());
      band.insert(band.end(), b.rbegin(), b.rend());
      add_polygon(std::move(band));
    }
  }
}

bool DrivableArea::contains(const Vec2& p) const {
  const auto it = cells_.find(key(p));
  if (it == cells_.end()) return false;
  for (int id : it->second) {
    if (id >= 0) {
      const Capsule& c = capsules_[static_cast<std::size_t>(id)];
      if (squared_distance_to_segment(p, c.a, c.b) <= c.r2) return true;
    } else if (point_in_polygon(p, polygons_[static_cast<std::size_t>(-1 - id)])) {
      return true;
    }
  }
  return false;
}

int DrivableArea::junction_at(const Vec2& p) const {
  const auto it = cells_.find(key(p));
  if (it == cells_.end()) return -1;
  for (int id : it->second) {
    if (id < 0 && static_cast<std::size_t>(-1 - id) < junction_count_ &&
        point_in_polygon(p, polygons_[static_cast<std::size_t>(-1 - id)])) return -1 - id;
  }
  return -1;
}

int DrivableArea::lane_at(const Vec2& p, bool internal_too) const {
  const auto it = cells_.find(key(p));
  if (it == cells_.end()) return -1;
  int internal = -1;
  for (int id : it->second) {
    if (id < 0) continue;
    const Capsule& c = capsules_[static_cast<std::size_t>(id)];
    if (squared_distance_to_segment(p, c.a, c.b) > c.r2) continue;
    if (!c.internal) return c.lane;
    if (internal < 0) internal = c.lane;
  }
  return internal_too ? internal : -1;
}

// ---- scenario -------------------------------------------------------------------------------

bool Scenario::lane_contains(int lane, const Vec2& p) const {
  const LaneGeometry& g = lanes_[static_cast<std::size_t>(lane)];
  const double r2 = 0.25 * g.width_m * g.width_m;
  for (std::size_t i = 1; i < g.shape.size(); ++i) {
    if (squared_distance_to_segment(p, g.shape[i - 1], g.shape[i]) <= r2) return true;
  }
  return false;
}

std::string Scenario::place_at(const Vec2& p) const {
  const int normal = drivable_.lane_at(p, false);
  if (normal >= 0) return lanes_[static_cast<std::size_t>(normal)].id;
  const int j = drivable_.junction_at(p);
  if (j >= 0) return junction_ids_[static_cast<std::size_t>(j)];
  const int any = drivable_.lane_at(p, true);
  return any >= 0 ? lanes_[static_cast<std::size_t>(any)].id : std::string();
}

// Two normal edges face each other across a centre line when they run anti-parallel (end to end
// directions within about 37 degrees of opposite) and their leftmost lanes lie side by side (the
// middle of each is within half the two widths plus 0.5 m of the other's centre line).
void Scenario::find_opposite_lanes() {
  opposite_.assign(lanes_.size(), {});
  struct Edge { std::vector<int> lanes; int leftmost = -1; Vec2 dir = Vec2::Zero(); };
  std::map<std::string, Edge> edges;
  for (int i = 0; i < static_cast<int>(lanes_.size()); ++i) {
    const LaneGeometry& l = lanes_[static_cast<std::size_t>(i)];
    if (l.internal || l.shape.size() < 2) continue;
    Edge& e = edges[l.edge_id];
    e.lanes.push_back(i);
    if (e.leftmost < 0 || l.index > lanes_[static_cast<std::size_t>(e.leftmost)].index) e.leftmost = i;
    e.dir += (l.shape.back() - l.shape.front()).normalized();
  }
  const auto midpoint = [&](int lane) {
    const auto& sh = lanes_[static_cast<std::size_t>(lane)].shape;
    const auto s = cumulative_length(sh);
    Vec2 p;
    double h;
    point_on_polyline(sh, s, 0.5 * s.back(), p, h);
    return p;
  };
  const auto distance_to = [&](int lane, const Vec2& p) {
    const auto& sh = lanes_[static_cast<std::size_t>(lane)].shape;
    double d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < sh.size(); ++i) d2 = std::min(d2, squared_distance_to_segment(p, sh[i - 1], sh[i]));
    return std::sqrt(d2);
  };
  for (auto& [id_e, e] : edges) {
    for (auto& [id_f, f] : edges) {
      if (id_e == id_f || e.dir.normalized().dot(f.dir.normalized()) > -0.8) continue;
      const double reach = 0.5 * (lanes_[static_cast<std::size_t>(e.leftmost)].width_m +
                                  lanes_[static_cast<std::size_t>(f.leftmost)].width_m) + 0.5;
      if (distance_to(f.leftmost, midpoint(e.leftmost)) > reach || distance_to(e.leftmost, midpoint(f.leftmost)) > reach) continue;
      for (int l : e.lanes) opposite_[static_cast<std::size_t>(l)].insert(opposite_[static_cast<std::size_t>(l)].end(), f.lanes.begin(), f.lanes.end());
    }
  }
}

int Scenario::lane_index(const std::string& id) const {
  const auto it = lane_by_id_.find(id);
  return it == lane_by_id_.end() ? -1 : it->second;
}

Scenario::Scenario(ManifestDef manifest, const NetGeometry& net) : manifest_(std::move(manifest)), lanes_(net.lanes) {
  for (int i = 0; i < static_cast<int>(lanes_.size()); ++i) lane_by_id_[lanes_[i].id] = i;
  std::vector<std::string> problems;
  const std::string where = (manifest_.dir / "scenario.ini").string();

  std::set<std::string> edges;
  for (const auto& lane : lanes_) edges.insert(lane.edge_id);
  for (const auto& e : manifest_.exit_edges) {
    if (!edges.count(e)) problems.push_back("exit edge '" + e + "' is not in the net " + manifest_.net_file.filename().string());
  }
  std::set<std::string> seen;
  for (const auto& id : manifest_.spawn_lanes) {
    if (!seen.insert(id).second) {
      problems.push_back("spawn lane '" + id + "' is listed twice");
      continue;
    }
    const int li = lane_index(id);
    if (li < 0) {
      problems.push_back("spawn lane '" + id + "' is not in the net (lane ids are <edge>_<index>, e.g. in_n_0)");
      continue;
    }
    if (lanes_[li].internal) {
      problems.push_back("spawn lane '" + id + "' is a junction-internal lane; spawn on a normal lane");
      continue;
    }
    const double need = manifest_.first_slot_m + (manifest_.slots_per_lane - 1) * manifest_.slot_spacing_m + 3.0;
    if (lanes_[li].length_m < need) {
      std::ostringstream msg;
      msg << "spawn lane '" << id << "' is " << lanes_[li].length_m << " m long but its " << manifest_.slots_per_lane
          << " slots need " << need << " m (first_slot_m + (slots_per_lane-1)*slot_spacing_m + 3 m); "
          << "lengthen the lane or use fewer slots";
      problems.push_back(msg.str());
      continue;
    }
    spawn_lanes_.push_back(li);
  }

  // Routes: shortest lane path (by length) from each spawn lane to each exit edge.
  std::set<std::string> exits(manifest_.exit_edges.begin(), manifest_.exit_edges.end());
  routes_.resize(spawn_lanes_.size());
  for (std::size_t k = 0; k < spawn_lanes_.size(); ++k) {
    const int start = spawn_lanes_[k];
    std::vector<double> dist(lanes_.size(), std::numeric_limits<double>::infinity());
    std::vector<int> prev(lanes_.size(), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    dist[start] = 0;
    queue.push({0, start});
    while (!queue.empty()) {
      const auto [d, u] = queue.top();
      queue.pop();
      if (d > dist[u]) continue;
      if (u != start && exits.count(lanes_[u].edge_id)) continue;  // a route ends on its exit lane
      for (const auto& next : lanes_[u].successors) {
        const int v = lane_index(next);
        if (v < 0) continue;
        const double nd = d + lanes_[u].length_m;
        if (nd < dist[v]) {
          dist[v] = nd;
          prev[v] = u;
          queue.push({nd, v});
        }
      }
    }
    for (const auto& exit : manifest_.exit_edges) {
      int best = -1;
      for (int v = 0; v < static_cast<int>(lanes_.size()); ++v) {
        if (lanes_[v].edge_id == exit && v != start && std::isfinite(dist[v]) && (best < 0 || dist[v] < dist[best])) best = v;
      }
      if (best < 0) continue;
      std::vector<int> path;
      for (int v = best; v >= 0; v = prev[v]) path.push_back(v);
      std::reverse(path.begin(), path.end());
      routes_[k].push_back(build_route(path));
    }
    if (routes_[k].empty()) {
      problems.push_back("spawn lane '" + lanes_[start].id + "' reaches no exit edge by SUMO connections; add connections "
                         "in the .con.xml or list other exits");
    }
  }

  // Every exit must be some spawn lane's destination: an exit no car can reach is a mistake in the
  // manifest or a missing connection (found here, not only by driving). Only once the spawn lanes
  // themselves are sound: a broken spawn lane leaves exits unreached for its own reason.
  const bool spawn_lanes_sound = problems.empty();
  for (const auto& exit : spawn_lanes_sound ? manifest_.exit_edges : std::vector<std::string>{}) {
    bool reached = false;
    for (const auto& from : routes_) {
      for (const RouteLine& r : from) reached = reached || r.exit_edge == exit;
    }
    if (!reached && edges.count(exit)) {
      problems.push_back("exit edge '" + exit + "' is reached by no spawn lane through SUMO connections; add the "
                         "connections to it in the .con.xml, or drop it from [exits]");
    }
  }

  // Slots.
  for (int li : spawn_lanes_) {
    const auto& lane = lanes_[li];
    const auto s = cumulative_length(lane.shape);
    for (int k = 0; k < manifest_.slots_per_lane; ++k) {
      SpawnSlot slot;
      slot.lane = li;
      slot.slot = k;
      slot.s_m = manifest_.first_slot_m + k * manifest_.slot_spacing_m;
      point_on_polyline(lane.shape, s, slot.s_m, slot.centre_m, slot.heading_rad);
      slots_.push_back(slot);
    }
  }
  if (static_cast<int>(slots_.size()) < manifest_.agents && problems.empty()) {
    problems.push_back("agents = " + std::to_string(manifest_.agents) + " but the spawn lanes hold only " +
                       std::to_string(slots_.size()) + " slots; lower agents or add spawn lanes");
  }
  if (!problems.empty()) {
    std::string msg = "scenario '" + manifest_.name + "' (" + where + ") is invalid:";
    for (const auto& p : problems) msg += "\n  - " + p;
    throw InputError(msg);
  }
  drivable_.build(net);
  junction_ids_ = net.junction_ids;
  junction_ids_.resize(net.junction_shapes.size());
  find_opposite_lanes();
}

RouteLine Scenario::build_route(const std::vector<int>& lane_path) const {
  RouteLine r;
  r.lanes = lane_path;
  for (std::size_t k = 0; k < lane_path.size(); ++k) {
    const auto& lane = lanes_[lane_path[k]];
    if (!lane.internal && (r.edges.empty() || r.edges.back() != lane.edge_id)) r.edges.push_back(lane.edge_id);
    for (const Vec2& p : lane.shape) {
      if (!r.points.empty() && (p - r.points.back()).norm() < 0.05) continue;
      if (!r.points.empty()) r.lane_of_segment.push_back(static_cast<int>(k));
      r.points.push_back(p);
    }
    r.s_m = cumulative_length(r.points);
    r.lane_end_s_m.push_back(r.s_m.back());
    double turn = 0;
    for (std::size_t i = 2; i < lane.shape.size(); ++i) {
      const Vec2 a = lane.shape[i - 1] - lane.shape[i - 2], b = lane.shape[i] - lane.shape[i - 1];
      turn += wrap_angle(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()));
    }
    r.lane_turn_rad.push_back(turn);
  }
  const auto& last = lanes_[lane_path.back()];
  r.exit_edge = last.edge_id;
  for (int i = 0; i < static_cast<int>(lanes_.size()); ++i) {
    if (lanes_[static_cast<std::size_t>(i)].edge_id != last.edge_id) continue;
    r.exit_width_m += lanes_[static_cast<std::size_t>(i)].width_m;
    r.exit_lanes.push_back(i);
  }
  return r;
}

}  // namespace starling
