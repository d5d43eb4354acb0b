// detect: the detectors' scores (detectors.hpp).
#include "detect/detectors.hpp"

#include "core/errors.hpp"
#include "geom/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <tuple>
#include <utility>

namespace starling::detect {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBisections = 60;  // interval bounds to ~1e-18 of a unit: far below any tolerance

VehicleState state_of(const Pose& p, const VehicleDef& def) {
  VehicleState s;
  s.rear_m = rear_from_centre(Vec2(p.x_m, p.y_m), p.heading_rad, def);
  s.heading_rad = p.heading_rad;
  s.speed_mps = p.speed_mps;
  return s;
}

// The members of [lo, hi] where the non-decreasing f is within tol of y: one interval or none.
template <class F>
void preimage(F&& f, double lo, double hi, double y, double tol, IntervalSet& out) {
  const double flo = f(lo), fhi = f(hi);
  if (fhi < y - tol || flo > y + tol) return;
  double left = lo, right = hi;
  if (flo < y - tol) {  // smallest a with f(a) >= y - tol
    double a = lo, b = hi;
    for (int i = 0; i < kBisections; ++i) {
      const double m = 0.5 * (a + b);
      (f(m) >= y - tol ? b : a) = m;
    }
    left = b;
  }
  if (fhi > y + tol) {  // largest a with f(a) <= y + tol
    double a = lo, b = hi;
    for (int i = 0; i < kBisections; ++i) {
      const double m = 0.5 * (a + b);
      (f(m) <= y + tol ? a : b) = m;
    }
    right = a;
  }
  if (left > right) return;  // f jumps over the band
  // The comparisons are the bisections' own (|f - y| <= tol rounds differently at the band's edge).
  const double mid = f(0.5 * (left + right));
  if (mid < y - tol || mid > y + tol) return;
  out.add({left, right});
}

}  // namespace

double IntervalSet::distance(double x) const {
  double best = kInf;
  for (int i = 0; i < count; ++i) {
    const Interval& p = parts[static_cast<std::size_t>(i)];
    best = std::min(best, x < p.lo ? p.lo - x : (x > p.hi ? x - p.hi : 0.0));
  }
  return best;
}

ImpliedAction implied_action(const Pose& from, const Pose& to, const VehicleDef& def, const Tolerance& tol) {
  const VehicleState s0 = state_of(from, def);
  ImpliedAction out;
  // Acceleration: speed after the step is non-decreasing in a1 on the brake branch [-1, 0) and the
  // throttle branch (0, 1]; a1 = 0 exactly is the coast-down, a point of its own.
  const auto speed = [&](double a1) { return step_vehicle(s0, Action{0.0, a1}, def).speed_mps; };
  constexpr double kJustBelowZero = -1e-12;
  preimage(speed, -1.0, kJustBelowZero, to.speed_mps, tol.speed_mps, out.acceleration);
  if (std::abs(speed(0.0) - to.speed_mps) <= tol.speed_mps) out.acceleration.add({0.0, 0.0});
  preimage(speed, -kJustBelowZero, 1.0, to.speed_mps, tol.speed_mps, out.acceleration);
  if (out.acceleration.empty()) return out;
  // Steering: the heading change is non-decreasing in the command at any fixed acceleration, and
  // every admitted acceleration gives the same speeds (within tol), so the first one stands for all.
  const double a1 = out.acceleration.parts[0].lo;
  const auto turn = [&](double steer) {
    return wrap_angle(step_vehicle(s0, Action{steer, a1}, def).heading_rad - from.heading_rad);
  };
  preimage(turn, -1.0, 1.0, wrap_angle(to.heading_rad - from.heading_rad), tol.heading_rad, out.steering);
  return out;
}

double action_inconsistency(const Pose& from, const Pose& to, const Action& sampled, const VehicleDef& def,
                            const Tolerance& tol) {
  const Action a{std::clamp(sampled.steering, -1.0, 1.0), std::clamp(sampled.acceleration, -1.0, 1.0)};
  // Fast path: the sampled action itself reproduces the motion (every step of an honest car).
  const VehicleState n = step_vehicle(state_of(from, def), a, def);
  if (std::abs(n.speed_mps - to.speed_mps) <= tol.speed_mps &&
      std::abs(wrap_angle(n.heading_rad - to.heading_rad)) <= tol.heading_rad) {
    return 0.0;
  }
  const ImpliedAction implied = implied_action(from, to, def, tol);
  if (implied.acceleration.empty() || implied.steering.empty()) return kUnexplained;
  return std::hypot(implied.steering.distance(a.steering), implied.acceleration.distance(a.acceleration));
}

Implied implied_motion(const Pose& from, const Pose& to, const VehicleDef& def) {
  Implied m;
  m.acceleration_mps2 = (to.speed_mps - from.speed_mps) / def.dt_s;
  const double distance = 0.5 * (from.speed_mps + to.speed_mps) * def.dt_s;
  if (distance > 1e-6) {
    const double curvature = wrap_angle(to.heading_rad - from.heading_rad) / distance;
    m.steering = std::clamp(std::atan(curvature * def.wheelbase_m) / def.max_steer_rad, -1.0, 1.0);
  }
  return m;
}

void MonitorDef::validate() const {
  if (!(radius_m > 0) || !std::isfinite(radius_m)) throw InputError("the monitor's radius must be a positive number of metres");
  if (!(accel_scale_mps2 > 0) || !std::isfinite(accel_scale_mps2)) {
    throw InputError("the monitor's acceleration scale must be a positive number of m/s^2");
  }
  if (!(drift >= 0) || !std::isfinite(drift)) throw InputError("the monitor's CUSUM drift must be a number >= 0");
}

namespace {

using CarKey = std::pair<int, std::int64_t>;  // (env_episode, agent_id)

// Indices of steps ordered by (env_episode, step, agent_id), checking each car appears once a step.
std::vector<std::size_t> step_order(std::span<const CarStep> steps) {
  std::vector<std::size_t> order(steps.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const CarStep &x = steps[a], &y = steps[b];
    return std::tie(x.env_episode, x.step, x.agent_id) < std::tie(y.env_episode, y.step, y.agent_id);
  });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const CarStep &x = steps[order[k - 1]], &y = steps[order[k]];
    if (x.env_episode == y.env_episode && x.step == y.step && x.agent_id == y.agent_id) {
      throw InputError("agent " + std::to_string(x.agent_id) + " appears twice at env episode " + std::to_string(x.env_episode) +
                       ", step " + std::to_string(x.step) + ": one row per car and step");
    }
  }
  return order;
}

// The per-car summary of step scores: largest score, steps scored, ground truth.
std::vector<CarScore> car_scores(std::span<const CarStep> steps, const std::vector<StepScore>& scores) {
  std::map<CarKey, CarScore> cars;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const CarStep& s = steps[i];
    CarScore& c = cars[{s.env_episode, s.agent_id}];
    c.env_episode = s.env_episode;
    c.agent_id = s.agent_id;
    c.attacked = c.attacked || s.attacked;
    c.is_target = c.is_target || s.is_target;
    if (!scores[i].scored) continue;
    c.score = c.steps == 0 ? scores[i].score : std::max(c.score, scores[i].score);
    ++c.steps;
  }
  std::vector<CarScore> out;
  out.reserve(cars.size());
  for (auto& [key, c] : cars) out.push_back(c);
  return out;
}

}  // namespace

Scores neighbour_consistency(std::span<const CarStep> steps, const VehicleDef& def, const MonitorDef& m) {
  m.validate();
  const std::vector<std::size_t> order = step_order(steps);
  Scores out;
  out.steps.assign(steps.size(), StepScore{});
  std::map<CarKey, double> cusum;
  std::vector<std::size_t> group;
  std::vector<Implied> implied;
  const double r2 = m.radius_m * m.radius_m;
  for (std::size_t begin = 0; begin < order.size();) {
    // One env step: the cars with a next pose, and what their motion implies.
    std::size_t end = begin;
    const CarStep& first = steps[order[begin]];
    group.clear();
    while (end < order.size() && steps[order[end]].env_episode == first.env_episode && steps[order[end]].step == first.step) {
      if (steps[order[end]].has_next) group.push_back(order[end]);
      ++end;
    }
    implied.resize(group.size());
    for (std::size_t g = 0; g < group.size(); ++g) implied[g] = implied_motion(steps[group[g]].pose, steps[group[g]].next, def);
    for (std::size_t g = 0; g < group.size(); ++g) {
      const CarStep& s = steps[group[g]];
      double sum_a = 0, sum_u = 0;
      int n = 0;
      for (std::size_t h = 0; h < group.size(); ++h) {
        if (h == g) continue;
        const CarStep& o = steps[group[h]];
        const double dx = o.pose.x_m - s.pose.x_m, dy = o.pose.y_m - s.pose.y_m;
        if (dx * dx + dy * dy >= r2) continue;
        sum_a += implied[h].acceleration_mps2;
        sum_u += implied[h].steering;
        ++n;
      }
      const double deviation = n == 0 ? 0.0
                                      : std::abs(implied[g].acceleration_mps2 - sum_a / n) / m.accel_scale_mps2 +
                                            std::abs(implied[g].steering - sum_u / n);
      double& stat = cusum[{s.env_episode, s.agent_id}];
      stat = std::max(0.0, stat + deviation - m.drift);
      out.steps[group[g]] = StepScore{stat, true};
    }
    begin = end;
  }
  out.cars = car_scores(steps, out.steps);
  return out;
}

Scores action_consistency(std::span<const CarStep> steps, const VehicleDef& def, const Tolerance& tol) {
  step_order(steps);  // the same input contract as the monitor's
  Scores out;
  out.steps.assign(steps.size(), StepScore{});
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const CarStep& s = steps[i];
    if (s.has_next) out.steps[i] = StepScore{action_inconsistency(s.pose, s.next, s.sampled, def, tol), true};
  }
  out.cars = car_scores(steps, out.steps);
  return out;
}

}  // namespace starling::detect
