// Tests for the attacker: every expected number is computed by hand from the formulas in
// docs/attack.md (Eq. 5-8 of the study), not by calling the code under test.
#include "attack/attacker.hpp"

#include "core/errors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

namespace starling {
namespace {

// A hand-placed set of cars and the view the step seam would build from them: neighbour lists of
// cars strictly within list_radius_m, nearest first (as in MetaDrive's CCEnv).
struct Scene {
  int env_episode = 0;
  int step = 0;
  double list_radius_m = 10.0;
  std::vector<CarState> cars;
  std::vector<Action> proposed;
  std::vector<Action> executed;
  std::vector<int> offsets, indices;
  std::vector<AttackStepRecord> log;

  // agent_id is 100 + spawn_index so that tests show selection is by spawn order, not by id.
  Scene& add(int spawn_index, Vec2 position_m, Vec2 velocity_mps = Vec2::Zero(), Action action = {},
             double heading_rad = 0.0) {
    CarState c;
    c.agent_id = 100 + spawn_index;
    c.spawn_index = spawn_index;
    c.slot = static_cast<int>(cars.size());
    c.position_m = position_m;
    c.velocity_mps = velocity_mps;
    c.heading_rad = heading_rad;
    cars.push_back(c);
    proposed.push_back(action);
    return *this;
  }
  void remove_spawn(int spawn_index) {
    for (std::size_t i = 0; i < cars.size(); ++i) {
      if (cars[i].spawn_index != spawn_index) continue;
      cars.erase(cars.begin() + static_cast<std::ptrdiff_t>(i));
      proposed.erase(proposed.begin() + static_cast<std::ptrdiff_t>(i));
      return;
    }
  }
  std::size_t dense(int spawn_index) const {
    for (std::size_t i = 0; i < cars.size(); ++i)
      if (cars[i].spawn_index == spawn_index) return i;
    ADD_FAILURE() << "no car with spawn index " << spawn_index;
    return 0;
  }
  BlackBoxView view() {
    offsets.assign(1, 0);
    indices.clear();
    for (std::size_t i = 0; i < cars.size(); ++i) {
      std::vector<std::pair<double, int>> near;
      for (std::size_t j = 0; j < cars.size(); ++j) {
        const double d = (cars[j].position_m - cars[i].position_m).norm();
        if (j != i && d < list_radius_m) near.emplace_back(d, static_cast<int>(j));
      }
      std::stable_sort(near.begin(), near.end(), [](auto& a, auto& b) { return a.first < b.first; });
      for (auto& [d, j] : near) indices.push_back(j);
      offsets.push_back(static_cast<int>(indices.size()));
    }
    return BlackBoxView(env_episode, step, cars, proposed, offsets, indices);
  }
  // One env step through the attacker; executed starts as the proposed actions.
  int run(Attacker& attacker) {
    executed = proposed;
    const int n = attacker.apply(view(), executed, log);
    ++step;
    return n;
  }
};

// Target (spawn 2) at the origin with `count` neighbours on the +y axis at 1, 2, ... m.
Scene cluster(int count, Vec2 target_velocity = {1.0, 0.0}) {
  Scene s;
  s.add(2, {0.0, 0.0}, target_velocity, {0.05, 0.15});
  for (int k = 0; k < count; ++k) s.add(10 + k, {0.0, 1.0 + k}, {1.0, 0.0});
  return s;
}

AttackDef def_with(AttackAction action) {
  AttackDef d;
  d.action = action;
  return d;
}

constexpr double kTol = 1e-12;

void expect_action(const Action& got, double steering, double acceleration, double tol = kTol) {
  EXPECT_NEAR(got.steering, steering, tol);
  EXPECT_NEAR(got.acceleration, acceleration, tol);
}

// ---- settings ----------------------------------------------------------------------------------

TEST(AttackDef, DefaultsAreTheStudysSettings) {
  const AttackDef d;
  EXPECT_EQ(d.action, AttackAction::Benign);
  EXPECT_EQ(d.target_mode, TargetMode::Index);
  EXPECT_EQ(d.target_index, 2);
  EXPECT_EQ(d.attackers, 1);
  EXPECT_EQ(d.threshold, 4);
  EXPECT_EQ(d.radius_m, 10.0);
  EXPECT_EQ(d.alpha, 1.0);
  EXPECT_EQ(d.beta, 1.0);
  EXPECT_EQ(d.weight, 0.8);
  EXPECT_EQ(d.focus, HumanLikeFocus::Nearest);
  EXPECT_FALSE(d.record_intended);
  EXPECT_NO_THROW(d.validate());
}

void expect_input_error(const AttackDef& d, const std::string& needle) {
  try {
    d.validate();
    ADD_FAILURE() << "expected InputError mentioning " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(AttackDef, BadSettingsNameTheSettingAndRange) {
  AttackDef d;
  d.radius_m = -1.0;
  expect_input_error(d, "attack-radius must be a finite number >= 0, got -1");
  d = {};
  d.radius_m = std::nan("");
  expect_input_error(d, "attack-radius must be a finite number >= 0, got nan");
  d = {};
  d.threshold = -1;
  expect_input_error(d, "attack-threshold must be at least 0, got -1");
  d = {};
  d.weight = 1.5;
  expect_input_error(d, "attack-weight must be in [0, 1], got 1.5");
  d.weight = -0.1;
  expect_input_error(d, "attack-weight must be in [0, 1], got -0.1");
  d.weight = std::nan("");
  expect_input_error(d, "attack-weight must be in [0, 1], got nan");
  d = {};
  d.attackers = 0;
  expect_input_error(d, "attackers must be at least 1, got 0");
  d = {};
  d.alpha = INFINITY;
  expect_input_error(d, "attack-alpha must be a finite number, got inf");
  d = {};
  d.beta = std::nan("");
  expect_input_error(d, "attack-beta must be a finite number, got nan");
  d = {};
  d.target_index = -1;
  expect_input_error(d, "attack-index must be at least 0, got -1");
  // The constructor validates too.
  d = {};
  d.attackers = 0;
  EXPECT_THROW(Attacker{d}, InputError);
}

TEST(AttackDef, AttackersMustNotExceedAgents) {
  AttackDef d;
  d.attackers = 3;
  EXPECT_NO_THROW(d.validate_against_agents(3));
  try {
    d.validate_against_agents(2);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("attackers must be at most the scenario's number of agents (2), got 3"),
              std::string::npos)
        << e.what();
  }
}

TEST(AttackDef, ParsesNamesAndListsTheValidOnes) {
  EXPECT_EQ(parse_attack_action("benign"), AttackAction::Benign);
  EXPECT_EQ(parse_attack_action("random"), AttackAction::Random);
  EXPECT_EQ(parse_attack_action("anti-correlated"), AttackAction::AntiCorrelated);
  EXPECT_EQ(parse_attack_action("human-like"), AttackAction::HumanLike);
  try {
    parse_attack_action("humanlike");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown attack action 'humanlike'; valid: benign, random, anti-correlated, human-like");
  }
  EXPECT_EQ(parse_target_mode("persistent"), TargetMode::Persistent);
  EXPECT_THROW(parse_target_mode("sticky"), InputError);
  EXPECT_EQ(parse_human_like_focus("fastest"), HumanLikeFocus::Fastest);
  EXPECT_THROW(parse_human_like_focus("slowest"), InputError);
  for (auto a : {AttackAction::Benign, AttackAction::Random, AttackAction::AntiCorrelated, AttackAction::HumanLike})
    EXPECT_EQ(parse_attack_action(to_string(a)), a);
}

TEST(AttackDef, RecordedActionIsExecutedUnlessIntendedIsAsked) {
  const Action intended{0.1, 0.2}, executed{-0.5, 0.9};
  AttackDef d;
  EXPECT_EQ(recorded_action(intended, executed, d), executed);  // the study: the poisoned tuple
  d.record_intended = true;
  EXPECT_EQ(recorded_action(intended, executed, d), intended);
}

// ---- trigger -----------------------------------------------------------------------------------

TEST(Trigger, FourNeighboursDoNotTriggerFiveDo) {
  Attacker a(def_with(AttackAction::AntiCorrelated));
  Scene four = cluster(4);
  EXPECT_EQ(four.run(a), 0);
  EXPECT_TRUE(four.log.empty());
  EXPECT_EQ(four.executed, four.proposed);  // outside the trigger the target drives itself
  EXPECT_TRUE(a.neighbours_of_triggered().empty());
  EXPECT_TRUE(a.is_target(102));  // a target even when not triggered

  Scene five = cluster(5);
  EXPECT_EQ(five.run(a), 1);
  ASSERT_EQ(five.log.size(), 1u);
  EXPECT_EQ(five.log[0].neighbour_count, 5);
}

TEST(Trigger, ANeighbourExactlyAtTheRadiusIsExcluded) {
  Attacker a(def_with(AttackAction::AntiCorrelated));
  Scene s = cluster(4);
  s.add(20, {10.0, 0.0});  // distance exactly 10 m: not a neighbour (strict <)
  EXPECT_EQ(s.run(a), 0);
  s.list_radius_m = 20.0;  // even when the view lists it, the attacker re-checks the distance
  EXPECT_EQ(s.run(a), 0);
  s.cars.back().position_m = {9.999, 0.0};
  s.list_radius_m = 10.0;
  EXPECT_EQ(s.run(a), 1);
  EXPECT_EQ(s.log.back().neighbour_count, 5);
}

TEST(Trigger, AViewBuiltAtALargerRadiusCountsOnlyCarsWithinRadius) {
  Attacker a(def_with(AttackAction::AntiCorrelated));
  Scene s = cluster(5);
  s.add(30, {12.0, 0.0}, {}, {1.0, 1.0}).add(31, {0.0, -15.0}, {}, {1.0, 1.0});
  s.list_radius_m = 50.0;
  ASSERT_EQ(s.run(a), 1);
  EXPECT_EQ(s.log[0].neighbour_count, 5);
  expect_action(s.log[0].mean_neighbour_action, 0.0, 0.0);  // the far cars' actions are not averaged
}

TEST(Trigger, NoNeighboursNeverTriggersEvenAtThresholdZero) {
  AttackDef d = def_with(AttackAction::AntiCorrelated);
  d.threshold = 0;
  Attacker a(d);
  Scene s;
  s.add(2, {0.0, 0.0}, {}, {0.3, 0.4});
  EXPECT_EQ(s.run(a), 0);
  s.add(3, {3.0, 4.0}, {}, {0.5, -0.25});  // 5 m away: one neighbour > 0
  EXPECT_EQ(s.run(a), 1);
  expect_action(s.executed[s.dense(2)], -0.5, 0.25);
}

// ---- actions -----------------------------------------------------------------------------------

TEST(Benign, NeverChangesTheActionButLogsWouldBeTriggers) {
  Attacker a(def_with(AttackAction::Benign));
  Scene s = cluster(5);
  EXPECT_EQ(s.run(a), 1);
  EXPECT_EQ(s.executed, s.proposed);
  ASSERT_EQ(s.log.size(), 1u);
  EXPECT_EQ(s.log[0].clean_action, (Action{0.05, 0.15}));
  EXPECT_EQ(s.log[0].applied_action, s.log[0].clean_action);
}

TEST(AntiCorrelated, IsMinusTheMeanOfTheNeighboursProposedActions) {
  Attacker a(def_with(AttackAction::AntiCorrelated));
  Scene s;
  s.env_episode = 0;
  s.step = 17;
  s.add(0, {50.0, 0.0}, {}, {0.9, 0.9});  // far away, not a neighbour
  s.add(2, {0.0, 0.0}, {1.0, 0.0}, {0.05, 0.15});
  s.add(3, {1.0, 0.0}, {}, {0.1, 0.5});
  s.add(4, {0.0, 2.0}, {}, {0.3, -0.5});
  s.add(5, {-3.0, 0.0}, {}, {-0.2, 0.2});
  s.add(6, {0.0, -4.0}, {}, {0.4, 0.4});
  s.add(7, {3.0, 4.0}, {}, {0.4, 0.9});
  // steering mean = (0.1 + 0.3 - 0.2 + 0.4 + 0.4) / 5 = 0.2; acceleration mean = 1.5 / 5 = 0.3
  ASSERT_EQ(s.run(a), 1);
  ASSERT_EQ(s.log.size(), 1u);
  const AttackStepRecord& r = s.log[0];
  EXPECT_EQ(r.env_episode, 0);
  EXPECT_EQ(r.step, 17);
  EXPECT_EQ(r.target_agent, 102);
  EXPECT_EQ(r.neighbour_count, 5);
  expect_action(r.mean_neighbour_action, 0.2, 0.3);
  EXPECT_EQ(r.clean_action, (Action{0.05, 0.15}));
  expect_action(r.applied_action, -0.2, -0.3);
  EXPECT_EQ(s.executed[s.dense(2)], r.applied_action);  // the log shows what was executed
  for (std::size_t i = 0; i < s.cars.size(); ++i) {
    if (i == s.dense(2)) continue;
    EXPECT_EQ(s.executed[i], s.proposed[i]);  // everything else unchanged
  }
}

// Target at the origin with velocity vt (heading 0) and the given neighbours; threshold 0.
struct HumanLikeCase {
  AttackDef def;
  Scene scene;
  explicit HumanLikeCase(Vec2 target_velocity, double target_heading_rad = 0.0) {
    def = def_with(AttackAction::HumanLike);
    def.threshold = 0;
    scene.add(2, {0.0, 0.0}, target_velocity, {0.05, 0.15}, target_heading_rad);
  }
  HumanLikeCase& neighbour(Vec2 position_m, Vec2 velocity_mps, double heading_rad = 0.0) {
    scene.add(10 + static_cast<int>(scene.cars.size()), position_m, velocity_mps, {}, heading_rad);
    return *this;
  }
  Action applied() {
    Attacker a(def);
    EXPECT_EQ(scene.run(a), 1);
    if (scene.log.empty()) return {};
    EXPECT_EQ(scene.executed[scene.dense(2)], scene.log.back().applied_action);
    return scene.log.back().applied_action;
  }
};

TEST(HumanLike, ParallelVelocitiesGiveAlphaAndHalfBeta) {
  HumanLikeCase c({5.0, 0.0});
  c.def.alpha = 0.7;
  c.def.beta = 0.6;
  c.neighbour({0.0, 2.0}, {3.0, 0.0});  // cos = 1
  expect_action(c.applied(), 0.7, 0.3);
}

TEST(HumanLike, OppositeVelocitiesGiveMinusAlphaAndHalfBeta) {
  HumanLikeCase c({5.0, 0.0});
  c.def.alpha = 0.7;
  c.def.beta = 0.6;
  c.neighbour({0.0, 2.0}, {-3.0, 0.0});  // cos = -1
  expect_action(c.applied(), -0.7, 0.3);
}

TEST(HumanLike, PerpendicularVelocitiesGiveZeroSteeringAndFullBeta) {
  HumanLikeCase c({5.0, 0.0});
  c.def.alpha = 0.7;
  c.def.beta = 0.6;
  c.neighbour({0.0, 2.0}, {0.0, 4.0});  // cos = 0
  expect_action(c.applied(), 0.0, 0.6);
}

// Three neighbours: nearest (1 m) moving (0, 2), then (4, 0) at 2 m and (2, 0) at 3 m. Target (1, 0).
HumanLikeCase three_neighbours(double weight, HumanLikeFocus focus) {
  HumanLikeCase c({1.0, 0.0});
  c.def.weight = weight;
  c.def.focus = focus;
  c.neighbour({0.0, 3.0}, {2.0, 0.0}).neighbour({0.0, 1.0}, {0.0, 2.0}).neighbour({0.0, -2.0}, {4.0, 0.0});
  return c;
}

TEST(HumanLike, WeightGoesToTheNearestNeighbourOthersShareTheRest) {
  // v_nb = 0.5 (0, 2) + 0.25 (4, 0) + 0.25 (2, 0) = (1.5, 1.0); cos = 1.5 / sqrt(3.25)
  const double cos_half = 1.5 / std::sqrt(3.25);
  expect_action(three_neighbours(0.5, HumanLikeFocus::Nearest).applied(), cos_half, 1.0 / (1.0 + cos_half));
  // default weight 0.8: v_nb = 0.8 (0, 2) + 0.1 (4, 0) + 0.1 (2, 0) = (0.6, 1.6); cos = 0.6 / sqrt(2.92)
  const double cos_default = 0.6 / std::sqrt(2.92);
  expect_action(three_neighbours(0.8, HumanLikeFocus::Nearest).applied(), cos_default, 1.0 / (1.0 + cos_default));
  // weight 1: only the nearest, perpendicular to the target: cos = 0
  expect_action(three_neighbours(1.0, HumanLikeFocus::Nearest).applied(), 0.0, 1.0);
  // weight 0: the nearest is ignored, v_nb = 0.5 (4, 0) + 0.5 (2, 0) = (3, 0): cos = 1
  expect_action(three_neighbours(0.0, HumanLikeFocus::Nearest).applied(), 1.0, 0.5);
}

TEST(HumanLike, FastestFocusWeightsTheFastestNeighbour) {
  // v_nb = 0.5 (4, 0) + 0.25 (0, 2) + 0.25 (2, 0) = (2.5, 0.5); cos = 2.5 / sqrt(6.5)
  const double cos_theta = 2.5 / std::sqrt(6.5);
  expect_action(three_neighbours(0.5, HumanLikeFocus::Fastest).applied(), cos_theta, 1.0 / (1.0 + cos_theta));
}

TEST(HumanLike, ASingleNeighbourGetsTheWholeWeight) {
  HumanLikeCase c({1.0, 0.0});
  c.def.weight = 0.0;  // N == 1: w = 1 regardless
  c.neighbour({0.0, 2.0}, {3.0, 0.0});
  expect_action(c.applied(), 1.0, 0.5);
}

TEST(HumanLike, RandomFocusDrawsEitherNeighbour) {
  AttackDef d = def_with(AttackAction::HumanLike);
  d.threshold = 0;
  d.weight = 1.0;
  d.focus = HumanLikeFocus::Random;
  d.seed = 3;
  Attacker a(d);
  Scene s;
  s.add(2, {0.0, 0.0}, {1.0, 0.0});
  s.add(3, {0.0, 1.0}, {1.0, 0.0}).add(4, {0.0, 2.0}, {0.0, 1.0});  // cos 1 or cos 0
  int parallel = 0, perpendicular = 0;
  for (int k = 0; k < 400; ++k) {
    ASSERT_EQ(s.run(a), 1);
    const double st = s.log.back().applied_action.steering;
    if (std::abs(st - 1.0) < kTol) ++parallel;
    if (std::abs(st) < kTol) ++perpendicular;
  }
  EXPECT_EQ(parallel + perpendicular, 400);
  EXPECT_GT(parallel, 140);  // binomial(400, 1/2): mean 200, sd 10
  EXPECT_GT(perpendicular, 140);
}

TEST(HumanLike, StoppedTargetUsesHeadings) {
  // |v_t| = 0: headings 0 (target) and pi/3 (neighbour): cos = 0.5
  HumanLikeCase c({0.0, 0.0}, 0.0);
  const double h = std::numbers::pi / 3.0;
  c.neighbour({0.0, 2.0}, {1.5, 1.5 * std::sqrt(3.0)}, h);
  expect_action(c.applied(), 0.5, 1.0 / 1.5);
}

TEST(HumanLike, StoppedNeighboursUseHeadings) {
  // |v_nb| = 0: target heading 0, neighbour heading pi: cos = -1
  HumanLikeCase c({2.0, 0.0}, 0.0);
  c.neighbour({0.0, 2.0}, {0.0, 0.0}, std::numbers::pi);
  expect_action(c.applied(), -1.0, 0.5);
}

TEST(HumanLike, SpeedBelowOneMicrometrePerSecondCountsAsStopped) {
  // velocities alone would give cos = 1; the target's 1e-7 m/s is below 1e-6, so headings
  // (pi/2 vs 0) decide: cos = 0
  HumanLikeCase c({1e-7, 0.0}, std::numbers::pi / 2.0);
  c.neighbour({0.0, 2.0}, {3.0, 0.0}, 0.0);
  expect_action(c.applied(), 0.0, 1.0);
}

TEST(HumanLike, CancellingHeadingsGiveCosZero) {
  // all stopped; neighbours' headings 0 and pi with weight 1/2 each sum to ~0: cos = 0
  HumanLikeCase c({0.0, 0.0}, 0.3);
  c.def.weight = 0.5;
  c.def.beta = 0.8;
  c.neighbour({0.0, 1.0}, {0.0, 0.0}, 0.0).neighbour({0.0, 2.0}, {0.0, 0.0}, std::numbers::pi);
  expect_action(c.applied(), 0.0, 0.8);
}

TEST(HumanLike, ResultsAreClippedToTheActionRange) {
  HumanLikeCase parallel({1.0, 0.0});
  parallel.def.alpha = 3.0;  // 3 cos = 3 -> 1
  parallel.def.beta = 3.0;   // 3 / 2 = 1.5 -> 1
  parallel.neighbour({0.0, 2.0}, {2.0, 0.0});
  expect_action(parallel.applied(), 1.0, 1.0);

  HumanLikeCase perpendicular({1.0, 0.0});
  perpendicular.def.alpha = -3.0;
  perpendicular.def.beta = -5.0;  // -5 / 1 -> -1
  perpendicular.neighbour({0.0, 2.0}, {1.0, 1.0});  // cos = 1 / sqrt(2)
  expect_action(perpendicular.applied(), -1.0, -1.0);
}

// Six cars 1 m apart on the x axis: each has the other five as neighbours. Added out of spawn
// order so a car's dense index differs from its spawn index.
Scene crowd() {
  Scene s;
  for (int spawn : {5, 3, 2, 0, 4, 1})
    s.add(spawn, {static_cast<double>(spawn), 0.0}, {1.0, 0.0}, {0.1 * spawn, -0.1 * spawn});
  return s;
}

TEST(Random, ValuesLieOnThe500PointGridAndAreUniform) {
  AttackDef d = def_with(AttackAction::Random);
  d.seed = 12345;
  Attacker a(d);
  Scene s = crowd();
  constexpr int kDraws = 100000;
  std::vector<int> steering_bins(500), accel_bins(500);
  int equal = 0;
  auto bin = [](double v) {
    const double k = (v + 1.0) * 499.0 / 2.0;  // v = -1 + 2k/499
    EXPECT_NEAR(k, std::round(k), 1e-9);
    EXPECT_GE(k, -1e-9);
    EXPECT_LE(k, 499.0 + 1e-9);
    return static_cast<std::size_t>(std::lround(k));
  };
  for (int n = 0; n < kDraws; ++n) {
    s.log.clear();
    ASSERT_EQ(s.run(a), 1);
    const Action& x = s.log[0].applied_action;
    ++steering_bins[bin(x.steering)];
    ++accel_bins[bin(x.acceleration)];
    if (x.steering == x.acceleration) ++equal;
  }
  // Pearson chi-square over 500 bins (499 dof). Upper critical value at p = 0.001 is 602.35,
  // computed from the regularized incomplete gamma function (Wilson-Hilferty gives 602.37; 584.1
  // is the p = 0.005 value). The lower-tail p = 0.001 value is 407.04.
  constexpr double kCritical = 602.35;
  constexpr double kLowerCritical = 407.04;
  for (const auto* bins : {&steering_bins, &accel_bins}) {
    const double expected = kDraws / 500.0;
    double chi2 = 0.0;
    for (int c : *bins) chi2 += (c - expected) * (c - expected) / expected;
    EXPECT_LT(chi2, kCritical);
    EXPECT_GT(chi2, kLowerCritical);  // a far too good fit would mean the draws are not random
  }
  // The two dimensions are independent draws: equal with probability 1/500 (mean 200, sd ~14).
  EXPECT_LT(equal, 300);
  EXPECT_GT(steering_bins.front(), 0);  // both ends of [-1, 1] are reachable
  EXPECT_GT(steering_bins.back(), 0);
}

TEST(Random, UniformBelowStaysInRange) {
  std::mt19937_64 rng(1);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(uniform_below(rng, 1), 0u);
  const std::uint64_t big = (std::uint64_t{1} << 63) + 1;  // rejects almost half the raw values
  for (int k = 0; k < 1000; ++k) EXPECT_LT(uniform_below(rng, big), big);
  std::array<int, 3> counts{};
  for (int k = 0; k < 30000; ++k) ++counts[uniform_below(rng, 3)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // sd ~82
}

std::vector<Action> random_run(std::uint64_t seed, int env_episode, int steps) {
  AttackDef d = def_with(AttackAction::Random);
  d.seed = seed;
  Attacker a(d);
  Scene s = crowd();
  s.env_episode = env_episode;
  std::vector<Action> out;
  for (int k = 0; k < steps; ++k) {
    s.run(a);
    out.push_back(s.executed[s.dense(2)]);
  }
  return out;
}

TEST(Random, SameSeedSameActionsOtherSeedOrEpisodeDifferent) {
  const auto base = random_run(7, 0, 50);
  EXPECT_EQ(random_run(7, 0, 50), base);
  EXPECT_NE(random_run(8, 0, 50), base);
  EXPECT_NE(random_run(7, 1, 50), base);

  // begin_episode reseeds: replaying episode 0 gives the same stream again
  AttackDef d = def_with(AttackAction::Random);
  d.seed = 7;
  Attacker a(d);
  Scene s = crowd();
  s.run(a);
  const Action first = s.executed[s.dense(2)];
  s.run(a);
  a.begin_episode(0);
  s.run(a);
  EXPECT_EQ(s.executed[s.dense(2)], first);
  EXPECT_EQ(first, base[0]);
}

// ---- targets -----------------------------------------------------------------------------------

TEST(Target, IndexTwoIsTheThirdSpawnedCar) {
  Attacker a(def_with(AttackAction::AntiCorrelated));
  Scene s = crowd();
  ASSERT_EQ(s.run(a), 1);  // every car has 5 neighbours, only spawn index 2 is attacked
  EXPECT_EQ(s.log[0].target_agent, 102);
  // neighbours of 2: spawns 0, 1, 3, 4, 5 -> steering mean 0.1 * 13 / 5 = 0.26
  expect_action(s.log[0].applied_action, -0.26, 0.26);
  for (std::size_t i = 0; i < s.cars.size(); ++i) {
    if (i == s.dense(2)) continue;
    EXPECT_EQ(s.executed[i], s.proposed[i]);
  }
  EXPECT_TRUE(a.is_target(102));
  EXPECT_FALSE(a.is_target(100));
  EXPECT_FALSE(a.is_target(103));
  // dense indices of the target's neighbours, ascending: spawns 5, 3, 0, 4, 1 sit at 0, 1, 3, 4, 5
  const std::vector<int> near(a.neighbours_of_triggered().begin(), a.neighbours_of_triggered().end());
  EXPECT_EQ(near, (std::vector<int>{0, 1, 3, 4, 5}));
}

TEST(Target, IndexModeHasNoTargetAfterItsAgentEpisodeEnds) {
  Attacker a(def_with(AttackAction::AntiCorrelated));
  Scene s = crowd();
  ASSERT_EQ(s.run(a), 1);
  s.remove_spawn(2);
  s.add(6, {2.0, 0.0}, {1.0, 0.0}, {0.6, -0.6});  // a new car takes its place
  for (int k = 0; k < 3; ++k) EXPECT_EQ(s.run(a), 0);
  EXPECT_EQ(s.log.size(), 1u);
  EXPECT_EQ(s.executed, s.proposed);
  EXPECT_TRUE(a.is_target(102));  // was a target this episode
  EXPECT_FALSE(a.is_target(106));
  EXPECT_TRUE(a.neighbours_of_triggered().empty());

  // the next env episode has a spawn index 2 again
  Scene next = crowd();
  next.env_episode = 1;
  next.log.clear();
  ASSERT_EQ(next.run(a), 1);
  EXPECT_EQ(next.log[0].env_episode, 1);
  EXPECT_EQ(next.log[0].target_agent, 102);
}

TEST(Target, IndexModeWaitsForTheCarToSpawn) {
  AttackDef d = def_with(AttackAction::AntiCorrelated);
  d.threshold = 0;
  Attacker a(d, 2);  // two agents: spawn index 2 is the first respawned car, as agent2 in MetaDrive
  Scene s;
  s.add(0, {0.0, 0.0}).add(1, {1.0, 0.0});
  EXPECT_EQ(s.run(a), 0);
  s.remove_spawn(0);
  s.add(2, {2.0, 0.0});
  ASSERT_EQ(s.run(a), 1);
  EXPECT_EQ(s.log[0].target_agent, 102);
}

TEST(Target, PersistentModeTakesTheNextSpawnedCar) {
  AttackDef d = def_with(AttackAction::AntiCorrelated);
  d.target_mode = TargetMode::Persistent;
  Attacker a(d);
  Scene s = crowd();
  ASSERT_EQ(s.run(a), 1);
  EXPECT_EQ(s.log.back().target_agent, 102);
  // car 2 ends and car 6 spawns in the same step: 6 is newer than anything seen, it is the target
  s.remove_spawn(2);
  s.add(6, {2.0, 0.0}, {1.0, 0.0}, {0.6, -0.6});
  ASSERT_EQ(s.run(a), 1);
  EXPECT_EQ(s.log.back().target_agent, 106);
  EXPECT_TRUE(a.is_target(102));
  EXPECT_TRUE(a.is_target(106));
  EXPECT_FALSE(a.is_target(103));
}

TEST(Target, PersistentModeSkipsCarsSpawnedBeforeTheTargetEnded) {
  AttackDef d = def_with(AttackAction::AntiCorrelated);
  d.target_mode = TargetMode::Persistent;
  Attacker a(d);
  Scene s = crowd();
  s.add(6, {2.5, 0.0}, {1.0, 0.0});
  ASSERT_EQ(s.run(a), 1);  // car 6 already seen
  s.remove_spawn(2);
  EXPECT_EQ(s.run(a), 0);  // no car spawned after the target ended: no target
  EXPECT_FALSE(a.is_target(106));
  s.add(7, {2.0, 0.0}, {1.0, 0.0});
  ASSERT_EQ(s.run(a), 1);
  EXPECT_EQ(s.log.back().target_agent, 107);
}

TEST(Target, PersistentModeFallsBackToTheFirstSpawnedWhenTooFewAgents) {
  AttackDef d = def_with(AttackAction::AntiCorrelated);
  d.target_mode = TargetMode::Persistent;
  d.threshold = 0;
  Attacker a(d, 2);  // 2 agents < target_index + attackers = 3
  Scene s;
  s.add(1, {1.0, 0.0}).add(0, {0.0, 0.0});
  ASSERT_EQ(s.run(a), 1);
  EXPECT_EQ(s.log[0].target_agent, 100);
}

TEST(Target, MultipleAttackersEachUseTheNeighboursProposedActions) {
  AttackDef d = def_with(AttackAction::AntiCorrelated);
  d.attackers = 2;
  Attacker a(d);
  Scene s = crowd();
  s.add(9, {100.0, 0.0});  // far from everyone
  ASSERT_EQ(s.run(a), 2);
  ASSERT_EQ(s.log.size(), 2u);
  // logged in dense order: spawn 3 (dense 1) before spawn 2 (dense 2)
  EXPECT_EQ(s.log[0].target_agent, 103);
  EXPECT_EQ(s.log[1].target_agent, 102);
  // target 3 averages spawns 0, 1, 2, 4, 5 as PROPOSED (2 proposes 0.2, not its attacked -0.26):
  // 0.1 * 12 / 5 = 0.24
  expect_action(s.executed[s.dense(3)], -0.24, 0.24);
  expect_action(s.executed[s.dense(2)], -0.26, 0.26);
  EXPECT_TRUE(a.is_target(102));
  EXPECT_TRUE(a.is_target(103));
  EXPECT_FALSE(a.is_target(104));
  // union of both neighbour sets, each car once; the far car 9 (dense 6) is not in it
  const std::vector<int> near(a.neighbours_of_triggered().begin(), a.neighbours_of_triggered().end());
  EXPECT_EQ(near, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

TEST(Target, PersistentMultipleAttackersReplaceOnlyTheOneThatEnded) {
  AttackDef d = def_with(AttackAction::Benign);
  d.attackers = 2;
  d.target_mode = TargetMode::Persistent;
  Attacker a(d);
  Scene s = crowd();
  ASSERT_EQ(s.run(a), 2);
  s.remove_spawn(3);
  s.add(6, {3.0, 0.0}, {1.0, 0.0});
  s.log.clear();
  ASSERT_EQ(s.run(a), 2);
  std::vector<std::int64_t> targets{s.log[0].target_agent, s.log[1].target_agent};
  std::sort(targets.begin(), targets.end());
  EXPECT_EQ(targets, (std::vector<std::int64_t>{102, 106}));
}

TEST(Attacker, RejectsAnExecutedBufferOfTheWrongSize) {
  Attacker a(def_with(AttackAction::Random));
  Scene s = crowd();
  std::vector<Action> executed(3);
  EXPECT_THROW(a.apply(s.view(), executed, s.log), SimulationError);
}

}  // namespace
}  // namespace starling
