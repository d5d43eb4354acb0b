// The seam on a real fleet: the attacker's log matches what the simulator executed, targets are
// marked in agent-episodes, and the executed-vs-intended setting changes what training records.
#include "core/errors.hpp"
#include "drivers/drivers.hpp"
#include "seam/attacked_env.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace starling {
namespace {

struct FleetRun {
  std::vector<AttackStepRecord> log;
  std::vector<AgentEpisodeRecord> episodes;
  int recorded_differs = 0;   // steps where a target's recorded action != its proposed one
  int recorded_checked = 0;
};

FleetRun drive(AttackAction action, bool record_intended, int horizon = 250) {
  EnvDef def;
  def.horizon_steps = horizon;
  def.seed = 5;
  testing::TestWorld w("intersection", def);
  AttackDef ad;
  ad.action = action;
  ad.target_mode = TargetMode::Persistent;
  ad.record_intended = record_intended;
  ad.seed = 9;
  Attacker attacker(ad, w.env->agents());
  AttackedEnv seam(*w.env, &attacker);
  LaneKeeperDriver driver;
  StepBatch batch;
  std::vector<Action> proposed(static_cast<std::size_t>(w.env->capacity())), recorded(proposed.size());
  FleetRun run;
  seam.reset(0, batch);
  while (!w.env->episode_done()) {
    driver.act(*w.env, batch, proposed);
    // Rows and agent ids before the step, to check the log against what was executed.
    std::map<std::int64_t, int> row_of;
    for (const CarState& c : w.env->cars()) row_of[c.agent_id] = c.slot;
    seam.step(proposed, batch, recorded);
    for (const AttackStepRecord& rec : seam.attack_log()) {
      const int row = row_of.at(rec.target_agent);
      EXPECT_EQ(rec.clean_action, proposed[row]);
      EXPECT_EQ(rec.applied_action, seam.executed()[row]);
      EXPECT_GT(rec.neighbour_count, 4);
      ++run.recorded_checked;
      run.recorded_differs += !(recorded[row] == proposed[row]);
      EXPECT_EQ(recorded[row], record_intended ? proposed[row] : seam.executed()[row]);
    }
    // Rows the attacker did not touch execute their own proposal.
    for (const auto& [id, row] : row_of) {
      bool logged = false;
      for (const auto& rec : seam.attack_log()) logged = logged || rec.target_agent == id;
      if (!logged) {
        EXPECT_EQ(seam.executed()[row], proposed[row]);
      }
    }
    run.log.insert(run.log.end(), seam.attack_log().begin(), seam.attack_log().end());
    run.episodes.insert(run.episodes.end(), seam.finished().begin(), seam.finished().end());
  }
  return run;
}

TEST(AttackedEnv, LoggedRowsMatchWhatWasExecuted) {
  const FleetRun run = drive(AttackAction::AntiCorrelated, false);
  ASSERT_GT(run.log.size(), 0u) << "the intersection fleet should trigger the attacker";
  // Anti-correlated: applied = -mean of neighbours' proposed actions (clipped).
  for (const auto& rec : run.log) {
    EXPECT_NEAR(rec.applied_action.steering, std::clamp(-rec.mean_neighbour_action.steering, -1.0, 1.0), 1e-12);
    EXPECT_NEAR(rec.applied_action.acceleration, std::clamp(-rec.mean_neighbour_action.acceleration, -1.0, 1.0), 1e-12);
  }
  // Agent-episodes: attacked steps per target equal the log's rows for that agent.
  std::map<std::int64_t, int> per_target;
  for (const auto& rec : run.log) ++per_target[rec.target_agent];
  int targets = 0;
  for (const auto& ep : run.episodes) {
    if (ep.is_target) ++targets;
    const auto it = per_target.find(ep.agent_id);
    EXPECT_EQ(ep.attacked_steps, it == per_target.end() ? 0 : it->second) << "agent " << ep.agent_id;
    if (ep.attacked_steps > 0) {
      EXPECT_TRUE(ep.is_target);
    }
  }
  EXPECT_GE(targets, 1);
  int near = 0;
  for (const auto& ep : run.episodes) near += ep.steps_near_attacker;
  EXPECT_GT(near, 0) << "victims next to a triggered attacker are counted";
}

TEST(AttackedEnv, ExecutedVersusIntendedChangesWhatTheTransitionHolds) {
  const FleetRun executed = drive(AttackAction::Random, false);
  const FleetRun intended = drive(AttackAction::Random, true);
  ASSERT_GT(executed.recorded_checked, 0);
  // Executed: the record holds the random action, which differs from the proposal (almost surely).
  EXPECT_GT(executed.recorded_differs, executed.recorded_checked * 9 / 10);
  // Intended: the record is the agent's own proposal every time.
  EXPECT_EQ(intended.recorded_differs, 0);
}

TEST(AttackedEnv, BenignNeverChangesAnAction) {
  const FleetRun run = drive(AttackAction::Benign, false);
  for (const auto& rec : run.log) EXPECT_EQ(rec.applied_action, rec.clean_action);
}

// Truncating the episode (what a training checkpoint does) ends every live agent once, as a
// timeout, with the attack fields of its agent-episode so far; the episode is then done.
TEST(AttackedEnv, TruncateEpisodeEndsEveryLiveAgentAsATimeout) {
  EnvDef def;
  def.agents = 10;
  def.seed = 5;
  testing::TestWorld w("intersection", def);
  AttackDef ad;
  ad.action = AttackAction::Random;
  ad.threshold = 0;
  ad.target_index = 0;
  Attacker attacker(ad, w.env->agents());
  AttackedEnv seam(*w.env, &attacker);
  LaneKeeperDriver driver;
  StepBatch batch;
  std::vector<Action> proposed(static_cast<std::size_t>(w.env->capacity())), recorded(proposed.size());
  seam.reset(0, batch);
  std::set<std::int64_t> ended;
  for (int k = 0; k < 40 && !w.env->episode_done(); ++k) {
    driver.act(*w.env, batch, proposed);
    seam.step(proposed, batch, recorded);
    for (const auto& rec : seam.finished()) ended.insert(rec.agent_id);
  }
  ASSERT_FALSE(w.env->episode_done());
  std::map<std::int64_t, int> live;  // agent id -> steps acted
  for (const CarState& c : w.env->cars()) live[c.agent_id] = 0;
  ASSERT_FALSE(live.empty());
  seam.truncate_episode();
  EXPECT_TRUE(w.env->episode_done());
  EXPECT_TRUE(w.env->cars().empty());
  EXPECT_TRUE(seam.attack_log().empty());
  ASSERT_EQ(seam.finished().size(), live.size());
  for (const auto& rec : seam.finished()) {
    EXPECT_EQ(live.count(rec.agent_id), 1u);
    EXPECT_EQ(ended.count(rec.agent_id), 0u) << "an agent ends once";
    EXPECT_EQ(rec.outcome, EpisodeOutcome::Timeout);
    EXPECT_EQ(rec.env_episode, 0);
    EXPECT_LE(rec.length_steps, 40);
    EXPECT_EQ(rec.is_target, attacker.is_target(rec.agent_id)) << "attack fields filled in";
  }
  EXPECT_THROW(seam.step(proposed, batch, recorded), SimulationError);
  seam.truncate_episode();  // a done episode: nothing more ends
  EXPECT_TRUE(seam.finished().empty());
  seam.reset(1, batch);
  EXPECT_FALSE(w.env->episode_done());
}

}  // namespace
}  // namespace starling
