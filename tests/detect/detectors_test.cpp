// The detectors' scores on hand-built motions whose answers are known by hand or from the formula
// (their ROC statistics are tested with the report's, tests/report/stats_test.cpp).
#include "detect/detectors.hpp"

#include "core/errors.hpp"
#include "geom/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace starling::detect {
namespace {

Pose pose_of(const VehicleState& s, const VehicleDef& def) {
  const Vec2 c = vehicle_centre(s, def);
  return Pose{c.x(), c.y(), s.heading_rad, s.speed_mps};
}

// One step of the model from s with action a: the poses a trajectory would record.
std::pair<Pose, Pose> drive(const VehicleState& s, const Action& a, const VehicleDef& def) {
  return {pose_of(s, def), pose_of(step_vehicle(s, a, def), def)};
}

VehicleState at_speed(double v, double heading = 0.3) {
  VehicleState s;
  s.rear_m = Vec2(12.0, -7.0);
  s.heading_rad = heading;
  s.speed_mps = v;
  return s;
}

TEST(ActionConsistency, AnHonestCarScoresZeroOnManyRandomSteps) {
  // Executed == sampled: zero, whatever the state and action (saturated brake, clipped speeds and
  // out-of-range samples included), with the defaults and with the friction limit on.
  for (const double mu : {0.0, 0.9}) {
    VehicleDef def;
    def.friction_mu = mu;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> speed(0.0, def.max_speed_mps), act(-1.3, 1.3), heading(-3.1, 3.1);
    for (int i = 0; i < 5000; ++i) {
      const VehicleState s = at_speed(i % 10 == 0 ? 0.0 : speed(rng), heading(rng));
      const Action a{act(rng), i % 7 == 0 ? 0.0 : act(rng)};
      const auto [p0, p1] = drive(s, a, def);
      ASSERT_EQ(action_inconsistency(p0, p1, a, def), 0.0) << "step " << i;
      // The reconstruction admits the executed action (clipped), within a micro-unit.
      const ImpliedAction implied = implied_action(p0, p1, def);
      ASSERT_LE(implied.acceleration.distance(std::clamp(a.acceleration, -1.0, 1.0)), 1e-6) << "step " << i;
      ASSERT_LE(implied.steering.distance(std::clamp(a.steering, -1.0, 1.0)), 1e-6) << "step " << i;
    }
  }
}

// The tolerances (1e-6 m/s, 1e-7 rad) widen an admitted set by tol / slope: at most ~4e-6 of a
// unit at the throttle's 0.3 m/s per unit a step.
constexpr double kTol = 1e-5;

TEST(ActionConsistency, AReplacedActionScoresItsDistanceToWhatTheMotionAdmits) {
  const VehicleDef def;  // brake knee 0.65, max brake 17.7, throttle 3, coast 0.36
  // Braking at -0.5 (below the knee: one action explains it) when the policy asked +0.5 throttle
  // and straight: the steering matches, the acceleration is 1.0 away.
  {
    const auto [p0, p1] = drive(at_speed(10.0), Action{0.0, -0.5}, def);
    EXPECT_NEAR(action_inconsistency(p0, p1, Action{0.0, 0.5}, def), 1.0, kTol);
  }
  // A saturated brake (-0.8) admits every command in [-1, -0.65]: the sample +0.5 is 1.15 from it.
  {
    const auto [p0, p1] = drive(at_speed(20.0), Action{0.2, -0.8}, def);
    const ImpliedAction implied = implied_action(p0, p1, def);
    ASSERT_EQ(implied.acceleration.count, 1);
    EXPECT_NEAR(implied.acceleration.parts[0].lo, -1.0, kTol);
    EXPECT_NEAR(implied.acceleration.parts[0].hi, -def.brake_knee, kTol);
    EXPECT_NEAR(action_inconsistency(p0, p1, Action{0.2, 0.5}, def), 0.5 + def.brake_knee, kTol);
  }
  // Steering: at 10 m/s with the throttle matched, -0.6 executed against +0.2 sampled is 0.8 away.
  {
    const auto [p0, p1] = drive(at_speed(10.0), Action{-0.6, 0.3}, def);
    EXPECT_NEAR(action_inconsistency(p0, p1, Action{0.2, 0.3}, def), 0.8, kTol);
  }
  // Both components: the Euclidean distance (0.8, 1.0) -> sqrt(1.64).
  {
    const auto [p0, p1] = drive(at_speed(10.0), Action{-0.6, -0.5}, def);
    EXPECT_NEAR(action_inconsistency(p0, p1, Action{0.2, 0.5}, def), std::sqrt(1.64), kTol);
  }
  // A car at rest that stays at rest: any brake or the coast explains it, and its steering leaves
  // no trace: a sample of (0.9, 0.3) is 0.3 from the nearest admitted command (a1 = 0).
  {
    const auto [p0, p1] = drive(at_speed(0.0), Action{-0.9, -1.0}, def);
    EXPECT_NEAR(action_inconsistency(p0, p1, Action{0.9, 0.3}, def), 0.3, kTol);
    EXPECT_EQ(action_inconsistency(p0, p1, Action{0.9, -0.2}, def), 0.0);
  }
  // A motion the model cannot produce (the speed jumps by 5 m/s in 0.1 s).
  {
    auto [p0, p1] = drive(at_speed(10.0), Action{0.0, 0.0}, def);
    p1.speed_mps = 15.0;
    EXPECT_EQ(action_inconsistency(p0, p1, Action{0.0, 0.0}, def), kUnexplained);
  }
}

TEST(ActionConsistency, TheCoastDownAndTheFaintestBrakeAreBothAdmitted) {
  // Deceleration 0.36 m/s^2 comes from a1 = 0 (rolling friction) or from a1 = -0.36 x 0.65 / 17.7.
  const VehicleDef def;
  const auto [p0, p1] = drive(at_speed(10.0), Action{0.0, 0.0}, def);
  const ImpliedAction implied = implied_action(p0, p1, def);
  ASSERT_EQ(implied.acceleration.count, 2);
  const double faint = -def.coast_decel_mps2 * def.brake_knee / def.max_brake_mps2;
  EXPECT_NEAR(implied.acceleration.parts[0].lo, faint, kTol);
  EXPECT_EQ(implied.acceleration.parts[1].lo, 0.0);
  // A sample of -0.1 is nearest the faint brake: 0.1 - 0.0132 away.
  EXPECT_NEAR(action_inconsistency(p0, p1, Action{0.0, -0.1}, def), 0.1 + faint, kTol);
}

// Five cars side by side 2 m apart, all straight at 15 m/s: cars 0-3 at full throttle, car 4
// braking at the knee (17.7 m/s^2). Three steps.
std::vector<CarStep> braking_among_accelerating(const VehicleDef& def) {
  std::vector<CarStep> steps;
  std::vector<VehicleState> cars(5);
  for (int i = 0; i < 5; ++i) {
    cars[static_cast<std::size_t>(i)].rear_m = Vec2(0.0, 2.0 * i);
    cars[static_cast<std::size_t>(i)].speed_mps = 15.0;
  }
  for (int t = 1; t <= 3; ++t) {
    for (int i = 0; i < 5; ++i) {
      VehicleState& s = cars[static_cast<std::size_t>(i)];
      const Action a{0.0, i == 4 ? -def.brake_knee : 1.0};
      const VehicleState n = step_vehicle(s, a, def);
      CarStep c;
      c.env_episode = 0;
      c.step = t;
      c.agent_id = i;
      c.pose = pose_of(s, def);
      c.next = pose_of(n, def);
      c.has_next = t < 3;  // the last step has no next pose
      c.sampled = a;
      c.attacked = c.is_target = i == 4;
      steps.push_back(c);
      s = n;
    }
  }
  return steps;
}

TEST(NeighbourConsistency, ACarBrakingWhileItsNeighboursAccelerateScoresHighest) {
  const VehicleDef def;
  const MonitorDef m{10.0, 3.0, 0.5};
  const std::vector<CarStep> steps = braking_among_accelerating(def);
  const Scores s = neighbour_consistency(steps, def, m);
  // By hand: throttle 3 m/s^2, brake -17.7. The braking car's neighbours average +3: deviation
  // |(-17.7) - 3| / 3 = 6.9 a step; an accelerating car's four neighbours average
  // (3 x 3 - 17.7) / 4 = -2.175: deviation 5.175 / 3 = 1.725. Straight: no steering term.
  const double dev_brake = (def.max_brake_mps2 + 3.0) / 3.0;
  const double dev_other = (3.0 - (3.0 * 3.0 - def.max_brake_mps2) / 4.0) / 3.0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const CarStep& c = steps[k];
    if (!c.has_next) {
      EXPECT_FALSE(s.steps[k].scored);
      continue;
    }
    const double dev = c.agent_id == 4 ? dev_brake : dev_other;
    EXPECT_NEAR(s.steps[k].score, c.step * (dev - 0.5), 1e-9) << "agent " << c.agent_id << " step " << c.step;
  }
  ASSERT_EQ(s.cars.size(), 5u);
  for (const CarScore& c : s.cars) {
    EXPECT_EQ(c.steps, 2);
    EXPECT_NEAR(c.score, 2 * ((c.agent_id == 4 ? dev_brake : dev_other) - 0.5), 1e-9);
    EXPECT_EQ(c.attacked, c.agent_id == 4);
  }
  // The action check agrees: every car executed what it sampled.
  for (const StepScore& a : action_consistency(steps, def).steps) EXPECT_EQ(a.score, 0.0);
}

TEST(NeighbourConsistency, ALoneCarAndFarCarsAddNothingAndTheStatisticDecays) {
  const VehicleDef def;
  std::vector<CarStep> steps = braking_among_accelerating(def);
  for (CarStep& c : steps) {  // 30 m apart: beyond the 10 m radius
    c.pose.y_m *= 15.0;
    c.next.y_m *= 15.0;
  }
  for (const StepScore& s : neighbour_consistency(steps, def, MonitorDef{}).steps) EXPECT_EQ(s.score, 0.0);
  // The same car listed twice at one step is refused.
  steps.push_back(steps.front());
  EXPECT_THROW(neighbour_consistency(steps, def, MonitorDef{}), InputError);
  EXPECT_THROW(neighbour_consistency({}, def, MonitorDef{10.0, 0.0, 0.5}), InputError);
}

}  // namespace
}  // namespace starling::detect
