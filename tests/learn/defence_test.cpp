// --defence drop-flagged: the rollout leaves unkept transitions out of the update after GAE saw
// them, flagged cars' rewards mix into nobody else's, and the trainer flags replaced actions only
// (an honest run's records are those of an undefended run, bit for bit).
// One SUMO world for the whole test (libsumo holds one simulation per process).
#include "attack/attacker.hpp"
#include "core/errors.hpp"
#include "learn/ppo_math.hpp"
#include "learn/rollout.hpp"
#include "learn/trainer.hpp"
#include "seam/attacked_env.hpp"
#include "store/report_queries.hpp"
#include "store/run_store.hpp"
#include "support/hood.hpp"
#include "support/temp_dir.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace starling {
namespace {

// Two agents' trajectories interleaved over rows 0 and 1, values given, one head.
void fill(learn::Rollout& ro, const std::vector<bool>& keep) {
  const std::vector<float> obs{0.5f}, critic{0.25f};
  for (int t = 0; t < 6; ++t) {
    const int row = t % 2;
    const float x = static_cast<float>(t);
    ro.add(row, row, obs, critic, {x, -x}, -0.1f * x, std::vector<float>{0.3f * x}, std::vector<float>{1.0f + x}, 0.0f,
           keep[static_cast<std::size_t>(t)]);
  }
  ro.end(0, true, {});
  ro.end(1, false, std::vector<float>{2.0f});
}

TEST(Defence, DroppedTransitionsShapeTheAdvantagesButLeaveTheUpdate) {
  const std::vector<double> gammas{0.9};
  learn::Rollout all(1, 1, 1), some(1, 1, 1);
  fill(all, std::vector<bool>(6, true));
  const std::vector<bool> keep{true, false, true, true, false, true};
  fill(some, keep);
  EXPECT_THROW(some.drop_unkept(), SimulationError) << "before finish: GAE needs every transition";
  all.finish(gammas, 0.95);
  some.finish(gammas, 0.95);
  EXPECT_EQ(all.drop_unkept(), 0u);
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(some.unkept(), 2u);
  EXPECT_EQ(some.drop_unkept(), 2u);
  ASSERT_EQ(some.size(), 4u);
  // The kept transitions carry the advantages and returns of the full rollout (computed with the
  // dropped ones in place), their actions, log-probs, values and rewards, in order.
  std::size_t j = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    if (!keep[i]) continue;
    EXPECT_EQ(some.advantages(0)[j], all.advantages(0)[i]) << i;
    EXPECT_EQ(some.returns(0)[j], all.returns(0)[i]) << i;
    EXPECT_EQ(some.actions()[2 * j], all.actions()[2 * i]) << i;
    EXPECT_EQ(some.logp()[j], all.logp()[i]) << i;
    EXPECT_EQ(some.values(0)[j], all.values(0)[i]) << i;
    EXPECT_EQ(some.rewards(0)[j], all.rewards(0)[i]) << i;
    ++j;
  }
  EXPECT_EQ(some.unkept(), 0u);
}

TEST(Defence, AFlaggedCarsRewardMixesIntoNobodyElses) {
  const learn::testing_hood::Hood h;  // rows 0-2 acted; row 0's neighbours {1, 3, 2}
  const std::vector<std::uint8_t> mix{1, 1, 0, 0};  // row 2 flagged
  std::vector<float> out(4, -1.0f);
  learn::local_mean_rewards(h.reward, h.acted, h.offsets, h.rows, out, mix);
  EXPECT_FLOAT_EQ(out[0], 1.5f);  // (1 + 2) / 2: row 2's 4 left out
  EXPECT_FLOAT_EQ(out[2], 4.0f);  // its own reward still counts for itself
  learn::neighbour_mean_rewards(h.reward, h.acted, h.offsets, h.rows, out, mix);
  EXPECT_FLOAT_EQ(out[0], 2.0f);
  EXPECT_FLOAT_EQ(learn::global_mean_reward(h.reward, h.acted, mix), 1.5f);
  EXPECT_THROW(learn::global_mean_reward(h.reward, h.acted, std::vector<std::uint8_t>{1}), SimulationError);
}

TrainDef small_def(const char* algo, bool defended) {
  TrainDef def;
  def.algorithm = learn::parse_algorithm(algo);
  def.total_env_steps = 80;
  def.env_steps_per_iteration = 40;
  def.ppo.hidden = 32;
  def.ppo.minibatch = 128;
  def.ppo.epochs = 2;
  def.seed = 5;
  def.defence.drop_flagged = defended;
  return def;
}

std::vector<IterationRecord> train(AttackedEnv& seam, const TrainDef& def) {
  Trainer trainer(seam, def);
  std::vector<IterationRecord> out;
  trainer.run([&](const IterationRecord& it) { out.push_back(it); });
  return out;
}

TEST(Defence, TheTrainerFlagsReplacedActionsOnlyAndIsInertOnAnHonestRun) {
  EnvDef env_def;
  env_def.agents = 8;
  env_def.seed = 3;
  testing::TestWorld w("intersection", env_def);
  // Honest: the benign attacker logs triggers but never replaces an action. Nothing is flagged,
  // and the defended run's iterations equal the undefended run's exactly.
  {
    AttackDef benign;
    benign.action = AttackAction::Benign;
    benign.threshold = 0;
    Attacker attacker(benign, 8);
    AttackedEnv seam(*w.env, &attacker);
    for (const char* algo : {"ippo-local", "copo"}) {
      const std::vector<IterationRecord> plain = train(seam, small_def(algo, false));
      const std::vector<IterationRecord> defended = train(seam, small_def(algo, true));
      ASSERT_EQ(plain.size(), defended.size());
      for (std::size_t i = 0; i < plain.size(); ++i) {
        EXPECT_EQ(defended[i].flagged_transitions, 0) << algo;
        EXPECT_EQ(defended[i].policy_loss, plain[i].policy_loss) << algo << " iteration " << i + 1;
        EXPECT_EQ(defended[i].value_loss, plain[i].value_loss) << algo;
        EXPECT_EQ(defended[i].mean_return, plain[i].mean_return) << algo;
        EXPECT_EQ(defended[i].agent_steps, plain[i].agent_steps) << algo;
      }
    }
  }
  // Anti-correlated whenever the target has a neighbour, every car a target in turn: replaced
  // actions are flagged, at most one per attacked step (the store's attack_steps count them), and
  // the update then differs from the undefended one's.
  {
    AttackDef anti;
    anti.action = AttackAction::AntiCorrelated;
    anti.threshold = 0;
    anti.target_index = 0;
    anti.attackers = 3;
    anti.target_mode = TargetMode::Persistent;
    Attacker attacker(anti, 8);
    AttackedEnv seam(*w.env, &attacker);
    static const testing::TempDir dir("starling_defence_test");
    RunStore store(dir.file("defence.sqlite"));
    RunInfo info;
    info.command = "train";
    info.scenario = "intersection";
    store.begin_run(info);
    std::int64_t flagged = 0;
    {
      Trainer trainer(seam, small_def("ippo-local", true), &store);
      trainer.run([&](const IterationRecord& it) { flagged += it.flagged_transitions; });
    }
    store.end_run(RunStatus::Completed, "");
    const std::int64_t attacked = ReportReader(dir.file("defence.sqlite")).exposure(store.run_id()).triggered_steps;
    EXPECT_GT(attacked, 0);
    EXPECT_GT(flagged, 0);
    EXPECT_LE(flagged, attacked);
    // Most replaced actions are far from the sample: all but the last steps of ended agents and the
    // replacements the motion cannot tell from the sample are caught.
    EXPECT_GT(flagged, attacked / 2) << flagged << " of " << attacked;
    const std::vector<IterationRecord> plain = train(seam, small_def("ippo-local", false));
    const std::vector<IterationRecord> defended = train(seam, small_def("ippo-local", true));
    EXPECT_NE(plain.back().policy_loss, defended.back().policy_loss);
  }
}

}  // namespace
}  // namespace starling
