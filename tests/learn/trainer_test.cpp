// The trainer end to end on a real scenario (SUMO): every algorithm collects and updates through
// the attacked seam, records go to the run store, checkpoints resume, mismatches are rejected.
// One SUMO world for the whole test (libsumo holds one simulation per process).
#include "attack/attacker.hpp"
#include "core/errors.hpp"
#include "support/temp_dir.hpp"
#include "learn/trainer.hpp"
#include "seam/attacked_env.hpp"
#include "store/run_store.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace starling {
namespace {

// A file in this test process's temporary directory (removed when the process exits).
std::string temp_file(const std::string& name) {
  static const testing::TempDir dir("starling_trainer_test");
  return dir.file(name);
}

TrainDef small_def(learn::Algorithm algorithm, std::int64_t total_env_steps) {
  TrainDef def;
  def.algorithm = algorithm;
  def.total_env_steps = total_env_steps;
  def.env_steps_per_iteration = 40;
  def.ppo.hidden = 32;
  def.ppo.minibatch = 128;
  def.ppo.epochs = 2;
  def.seed = 4;
  return def;
}

void expect_sane(const IterationRecord& it) {
  for (double x : {it.policy_loss, it.value_loss, it.entropy, it.approx_kl, it.clip_fraction, it.explained_variance,
                   it.agent_steps_per_s, it.sim_s, it.inference_s, it.update_s}) {
    EXPECT_TRUE(std::isfinite(x));
  }
  EXPECT_GE(it.approx_kl, -1e-6);
  EXPECT_GE(it.clip_fraction, 0.0);
  EXPECT_GT(it.value_loss, 0.0);
  EXPECT_GT(it.agent_steps_per_s, 0.0);
}

TEST(Trainer, EveryAlgorithmTrainsThroughTheAttackedSeamAndResumes) {
  EnvDef env_def;
  env_def.agents = 8;
  env_def.seed = 3;
  testing::TestWorld w("intersection", env_def);
  AttackDef attack;
  attack.action = AttackAction::Random;
  attack.threshold = 0;  // trigger whenever the target has a neighbour: exercises re-scored actions
  attack.target_index = 0;
  Attacker attacker(attack, 8);
  AttackedEnv seam(*w.env, &attacker);

  const std::string db = temp_file("train.sqlite");
  const std::string ckpt = temp_file("ippo_local.ckpt");
  RunStore store(db);
  RunInfo info;
  info.command = "train";
  info.scenario = "intersection";
  info.torch_version = torch_version();
  store.begin_run(info);
  EXPECT_EQ(torch_version().rfind("1.", 0), 0u);

  // ippo-local: two iterations, checkpoint at the end.
  {
    TrainDef def = small_def(learn::parse_algorithm("ippo-local"), 80);
    def.checkpoint_path = ckpt;
    def.checkpoint_every = 0;
    Trainer trainer(seam, def, &store);
    EXPECT_EQ(trainer.total_iterations(), 2);
    int seen = 0;
    trainer.run([&](const IterationRecord& it) {
      ++seen;
      EXPECT_EQ(it.iteration, seen);
      EXPECT_EQ(it.env_steps, 40 * seen);
      // 8 agents at reset; active + dying cars never exceed 8, so at most 8 samples per env step.
      EXPECT_LE(it.agent_steps, 8 * 40 * seen);
      EXPECT_GT(it.agent_steps, 4 * 40 * seen);
      EXPECT_LE(it.mean_active_agents + it.mean_wrecks, 8.0 + 1e-9);
      EXPECT_GT(it.mean_active_agents, 0.0);
      expect_sane(it);
      EXPECT_EQ(it.lcf_mean, 0.0);
    });
    EXPECT_TRUE(trainer.done());
    EXPECT_EQ(seen, 2);
    // The last iteration is a checkpoint iteration: it ended the env episode in progress, so
    // the next (resumed) iteration starts env episode 1.
    EXPECT_EQ(trainer.progress().env_episode, 1);
    EXPECT_TRUE(std::filesystem::exists(ckpt));
    EXPECT_FALSE(std::filesystem::exists(ckpt + ".tmp"));
  }
  // Resume it with a larger budget: continues at iteration 3 from 80 env steps.
  {
    TrainDef def = small_def(learn::parse_algorithm("ippo-local"), 120);
    def.resume_path = ckpt;
    Trainer trainer(seam, def, &store);
    EXPECT_EQ(trainer.progress().iteration, 2);
    EXPECT_EQ(trainer.progress().env_steps, 80);
    EXPECT_EQ(trainer.progress().env_episode, 1);
    EXPECT_EQ(trainer.progress().run_id, store.run_id()) << "the checkpoint names the run it recorded into";
    const IterationRecord it = trainer.run_iteration();
    EXPECT_EQ(it.iteration, 3);
    EXPECT_EQ(it.env_steps, 120);
    // The last iteration ends its env episode: the 8 live agents end as timeouts in it.
    EXPECT_GE(it.agent_episodes, 8);
    EXPECT_GT(it.timeout_rate, 0.0);
    EXPECT_TRUE(trainer.done());
    EXPECT_THROW(trainer.run_iteration(), SimulationError);
  }
  // A checkpoint of another algorithm is rejected.
  {
    TrainDef def = small_def(learn::parse_algorithm("copo"), 40);
    def.resume_path = ckpt;
    EXPECT_THROW(Trainer(seam, def, &store), InputError);
  }
  // copo: the LCF distribution is reported and moved by the meta step.
  {
    TrainDef def = small_def(learn::parse_algorithm("copo"), 40);
    def.lcf.lr = 1e-2;
    store.end_run(RunStatus::Completed);
    store.begin_run(info);  // iteration numbers are unique per run
    Trainer trainer(seam, def, &store);
    const IterationRecord it = trainer.run_iteration();
    expect_sane(it);
    EXPECT_GT(it.lcf_std, 0.0);
    EXPECT_NE(it.lcf_mean, 0.0);
    EXPECT_LT(std::abs(it.lcf_mean), 1.0);
  }
  // Evaluation of a resumed checkpoint: whole episodes with the mean action, no learning.
  {
    TrainDef def = small_def(learn::parse_algorithm("ippo-local"), 120);
    def.resume_path = ckpt;
    Trainer trainer(seam, def, nullptr);
    const auto before = trainer.progress();
    const auto records = trainer.evaluate(1, /*deterministic=*/true);
    EXPECT_GE(records.size(), 8u);  // every agent of the episode ends exactly once
    for (const auto& rec : records) EXPECT_EQ(rec.iteration, -1);
    EXPECT_EQ(trainer.progress().iteration, before.iteration);
    EXPECT_EQ(trainer.progress().env_episode, before.env_episode + 1);
    EXPECT_THROW(trainer.evaluate(0, true), InputError);
  }
  // mfpo and ippo: one iteration each.
  for (learn::Algorithm a : {learn::parse_algorithm("mfpo"), learn::parse_algorithm("ippo")}) {
    store.end_run(RunStatus::Completed);
    store.begin_run(info);
    Trainer trainer(seam, small_def(a, 40), &store);
    expect_sane(trainer.run_iteration());
  }
  store.end_run(RunStatus::Completed);
}


// TrainDef::overlap: the update of rollout k runs while rollout k + 1 is collected. The first
// rollout is collected with the initial weights in both modes and the same sampling stream, so its
// agent-episodes equal the synchronous run's; iteration 1 reports no update (none had finished),
// the later ones the lagged update's; the last (a checkpoint iteration) drains the pipeline; the
// same seed gives the same records twice.
TEST(Trainer, OverlapLagsTheUpdateByOneIterationAndIsDeterministic) {
  EnvDef env_def;
  env_def.agents = 8;
  env_def.seed = 3;
  testing::TestWorld w("intersection", env_def);
  AttackedEnv seam(*w.env, nullptr);
  auto play = [&](bool overlap) {
    TrainDef def = small_def(learn::parse_algorithm("copo"), 120);  // 3 iterations of 40
    def.checkpoint_every = 0;
    def.overlap = overlap;
    Trainer trainer(seam, def, nullptr);
    std::vector<IterationRecord> its;
    trainer.run([&](const IterationRecord& it) { its.push_back(it); });
    return std::make_pair(its, trainer.evaluate(1, true));
  };
  const auto sync = play(false);
  const auto a = play(true);
  const auto b = play(true);
  ASSERT_EQ(a.first.size(), 3u);
  EXPECT_EQ(a.first[0].value_loss, 0.0);  // no update finished during iteration 1
  EXPECT_EQ(a.first[0].agent_steps, sync.first[0].agent_steps);
  EXPECT_EQ(a.first[0].success_rate, sync.first[0].success_rate);
  EXPECT_EQ(a.first[0].mean_return, sync.first[0].mean_return);
  for (int k : {1, 2}) expect_sane(a.first[static_cast<std::size_t>(k)]);
  // Rollouts 2 and 3 were collected with other weights than the synchronous run's.
  EXPECT_NE(a.first[2].policy_loss, sync.first[2].policy_loss);
  EXPECT_NE(a.first[2].value_loss, sync.first[2].value_loss);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a.first[k].policy_loss, b.first[k].policy_loss) << k;
    EXPECT_EQ(a.first[k].mean_return, b.first[k].mean_return) << k;
    EXPECT_EQ(a.first[k].lcf_mean, b.first[k].lcf_mean) << k;
  }
  ASSERT_EQ(a.second.size(), b.second.size());
  for (std::size_t k = 0; k < a.second.size(); ++k) {
    EXPECT_EQ(a.second[k].episode_return, b.second[k].episode_return) << k;
  }
}

// TrainDef::overlap across checkpoints: a checkpoint iteration before the last does not drain the
// pipeline. Its update runs during the next collection and the worker then writes its checkpoint,
// so every iteration after the first reports an update, the hook sees each checkpoint once, in
// order, after it landed, and the checkpoint of iteration 2 holds what a run whose last
// iteration is 2 writes when it drains (the same rollouts and updates): resumed, the two record
// the same iteration 3.
TEST(Trainer, OverlapKeepsThePipelineFullAcrossCheckpoints) {
  EnvDef env_def;
  env_def.agents = 8;
  env_def.seed = 3;
  testing::TestWorld w("intersection", env_def);
  AttackedEnv seam(*w.env, nullptr);
  const auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  auto def_of = [&](std::int64_t steps, const std::string& path) {
    TrainDef def = small_def(learn::parse_algorithm("copo"), steps);  // 40 env steps per iteration
    def.ppo.lr_anneal = false;  // the two runs' budgets differ; their learning rates must not
    def.checkpoint_every = 2;
    def.overlap = true;
    def.checkpoint_path = path;
    return def;
  };

  const std::string five = temp_file("overlap_five.ckpt");
  Trainer trainer(seam, def_of(200, five), nullptr);
  std::vector<std::pair<int, int>> landed;  // (iteration running, checkpoint iteration)
  std::map<int, std::string> files;
  int running = 0;
  trainer.on_checkpoint([&](int k) {
    landed.emplace_back(running, k);
    files[k] = bytes(five);
  });
  std::vector<IterationRecord> its;
  while (!trainer.done()) {
    running = trainer.progress().iteration + 1;
    its.push_back(trainer.run_iteration());
  }
  ASSERT_EQ(its.size(), 5u);
  EXPECT_EQ(its[0].value_loss, 0.0);  // no update had finished during iteration 1
  for (std::size_t k = 1; k < its.size(); ++k) EXPECT_GT(its[k].value_loss, 0.0) << "iteration " << k + 1;
  const std::vector<std::pair<int, int>> expected = {{3, 2}, {5, 4}, {5, 5}};
  EXPECT_EQ(landed, expected);

  const std::string two = temp_file("overlap_two.ckpt");
  Trainer shorter(seam, def_of(80, two), nullptr);
  shorter.run();
  ASSERT_FALSE(files[2].empty());
  const std::string at2 = temp_file("overlap_at2.ckpt");
  std::ofstream(at2, std::ios::binary) << files[2];

  // Both checkpoints of iteration 2 hold the same learner (weights, optimiser moments, normaliser,
  // RNG) and trainer state: resumed synchronously, they record the same iteration 3. (Their bytes
  // differ: LibTorch numbers the modules of each archive per process.)
  auto resume_from = [&](const std::string& path) {
    TrainDef def = def_of(200, temp_file("overlap_resumed.ckpt"));
    def.overlap = false;
    def.resume_path = path;
    Trainer t(seam, def, nullptr);
    EXPECT_EQ(t.progress().iteration, 2);
    EXPECT_EQ(t.progress().env_steps, 80);
    return t.run_iteration();
  };
  const IterationRecord deferred = resume_from(at2), drained = resume_from(two);
  expect_sane(deferred);
  EXPECT_EQ(deferred.iteration, 3);
  EXPECT_EQ(deferred.policy_loss, drained.policy_loss);
  EXPECT_EQ(deferred.value_loss, drained.value_loss);
  EXPECT_EQ(deferred.mean_return, drained.mean_return);
  EXPECT_EQ(deferred.lcf_mean, drained.lcf_mean);
  EXPECT_EQ(deferred.kl_coeff, drained.kl_coeff);
}

}  // namespace
}  // namespace starling
