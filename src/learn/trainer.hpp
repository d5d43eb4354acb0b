// learn: the training loop, as a plain C++ facade that includes no LibTorch header, so the CLI
// can drive training without compiling LibTorch. One shared policy drives every agent of an
// AttackedEnv (the seam: propose -> attacker -> execute). Each iteration collects
// env_steps_per_iteration env steps (all agents' samples), updates the learner (PPO; CoPO adds
// the LCF meta step), writes the IterationRecord and the iteration's AgentEpisodeRecords and
// AttackStepRecords to the RunStore (flushed once per iteration), and checkpoints when due.
// docs/learning.md documents every setting and the collection rules.
#pragma once

#include "core/records.hpp"
#include "learn/learner.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace starling {

class AttackedEnv;
class RunStore;

// The training loop's own settings, one row each (core/setting.hpp); the algorithm and the
// precision are choices the CLI parses, the seed is the environment's (--seed).
#define STARLING_TRAIN_SETTINGS(X)                                                                                    \
  X(total_env_steps, std::int64_t, 1'000'000, "env-steps", "", "env steps", at_least(1),                               \
    "training budget (each env step carries every live agent's sample); the run has ceil(budget / "                   \
    "--steps-per-iteration) iterations")                                                                             \
  X(env_steps_per_iteration, int, 1024, "steps-per-iteration", "", "env steps", closed(1, 1'000'000),                 \
    "env steps collected per PPO update")                                                                            \
  X(torch_threads, int, 1, "torch-threads", "", "", at_least(0),                                                      \
    "LibTorch threads, at most the machine's hardware threads (1 = reproducible, 0 = LibTorch's default)")            \
  X(overlap, bool, false, "overlap", "", "", any(),                                                                   \
    "true: collect the next rollout while a second thread updates on the last one (one iteration of policy lag, "    \
    "both cores in one run; a checkpoint is written once its iteration's update is done; the last iteration updates "  \
    "synchronously; PPO's clip is then centred on the learner's "                                                     \
    "policy with behaviour weights, docs/learning.md); false: synchronous (bit-reproducible with --torch-threads 1)")  \
  X(checkpoint_every, int, 10, "checkpoint-every", "", "iterations", at_least(0),                                      \
    "iterations between checkpoints (0 = only at the end); each checkpoint ends the env episode in progress")

// The trainer's defence against poisoned cars (docs/defence.md). With drop_flagged, every live
// car's step is scored by the action-consistency check (detect/detectors.hpp: the sampled action's
// distance to the actions its motion admits, from its poses before and after the step); a step
// scoring above the threshold is flagged: the transition still links its trajectory (GAE), but
// it is left out of the update, and the car's reward is left out of its neighbours' mixed rewards
// (ippo-local's local mean, CoPO's neighbourhood and global rewards) in that step.
#define STARLING_DEFENCE_SETTINGS(X)                                                                                  \
  X(threshold, double, 0.05, "defence-threshold", "", "action units", open_closed(0, 4),                              \
    "--defence drop-flagged flags a step whose sampled action lies farther than this (Euclidean, in action units) "  \
    "from every action the car's motion admits; an honest car scores 0 (up to ~1e-5), a replaced action up to 2.83")

struct DefenceDef {
  STARLING_SETTINGS(STARLING_DEFENCE_SETTINGS)  // threshold
  bool drop_flagged = false;                    // --defence: none (false) or drop-flagged
};

struct TrainDef {
  STARLING_SETTINGS(STARLING_TRAIN_SETTINGS)
  DefenceDef defence;                       // --defence, --defence-threshold
  learn::Algorithm algorithm;               // a registered algorithm (learn/algorithm.hpp); default ippo
  learn::PpoDef ppo;                        // PPO hyperparameters (learn/settings.hpp)
  learn::LcfDef lcf;                        // CoPO LCF settings (learn/settings.hpp)
  // The neighbourhood radius of ippo-local, mfpo and copo is the environment's
  // (EnvDef::neighbour_radius_m): their neighbourhoods are the env's StepBatch CSR.
  std::uint64_t seed = 0;                   // learner seed (nets, sampling, shuffles) and LCF draws
  learn::Precision precision = learn::Precision::Fp32;  // network compute precision (learn/precision.hpp)
  std::string checkpoint_path;              // "" = no checkpoints
  std::string resume_path;                  // "" = start fresh; else a checkpoint to continue from
  // Every row's range, torch_threads against the machine's hardware threads, then PpoDef and
  // LcfDef's checks; InputError naming each setting as `name` spells it.
  void validate(SettingNamer name = setting_key) const;

  learn::LearnerDef learner_def(int obs_dim) const;
};

// Where the run stands; saved in checkpoints.
struct TrainProgress {
  int iteration = 0;              // iterations completed
  std::int64_t env_steps = 0;     // cumulative
  std::int64_t agent_steps = 0;   // cumulative
  int env_episode = 0;            // the env episode being played (or next to start)
  std::int64_t run_id = -1;       // the store's run at the last checkpoint loaded (-1: none / unknown)
};

class Trainer {
 public:
  // env and store (may be null: no records written) must outlive the Trainer. The caller owns
  // the run row (RunStore::begin_run / end_run). Loads def.resume_path when set (InputError if
  // it is of another algorithm or observation size, or unreadable).
  Trainer(AttackedEnv& env, const TrainDef& def, RunStore* store = nullptr);
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  const TrainDef& def() const;
  int total_iterations() const;
  bool done() const;
  const TrainProgress& progress() const;
  // Where iterations are recorded from now on (null: nowhere); same lifetime rule as the
  // constructor's. Checkpoints save the store's current run_id.
  void set_store(RunStore* store);

  // Runs one iteration: collect, update, record, checkpoint if due (and after the last one).
  // A checkpoint iteration (every checkpoint_every-th and the last, whether or not
  // checkpoint_path is set) ends the env episode in progress: its live agents end as timeouts in
  // this iteration and the next iteration starts a fresh env episode, so a run resumed from the
  // checkpoint records what an uninterrupted one does (docs/learning.md section 5).
  // Throws SimulationError naming the iteration on a non-finite action, loss or statistic; the
  // iteration's records are then not written. Polls core/interrupt.hpp's interrupt_signal()
  // before each env step and throws Interrupted when a handled signal arrived: the iteration is
  // abandoned (nothing of it recorded) and the trainer must not be used further.
  IterationRecord run_iteration();
  // Runs iterations until done(), calling on_iteration after each.
  void run(const std::function<void(const IterationRecord&)>& on_iteration = {});

  // Plays `episodes` whole env episodes with the current policy and no learning (the normaliser
  // is frozen): the mean action when deterministic, else samples; copo agents use the LCF mean
  // when deterministic, else draw as in training. Agent-episode and attack-step records (iteration
  // -1) go to store when given. Env episodes continue the trainer's episode numbering. Returns the
  // records. Throws Interrupted at a step boundary after a handled signal (the rows added so far
  // stay buffered in store).
  std::vector<AgentEpisodeRecord> evaluate(int episodes, bool deterministic, RunStore* store = nullptr);

  // Writes a checkpoint now (atomically: temp file then rename).
  void save_checkpoint(const std::string& path) const;
  // Called (on the caller's thread, inside run_iteration) with a checkpoint iteration's number
  // once its checkpoint file is written: synchronous runs and the last iteration write their
  // own; with overlap the checkpoint of an earlier checkpoint iteration is written by the update
  // thread after that iteration's update, which runs during the next iteration's collection, and
  // the hook is called at the end of that next iteration.
  void on_checkpoint(std::function<void(int)> hook);
  // Whether iteration `iteration` (1-based) is a checkpoint iteration: every checkpoint_every-th
  // and the last (run_iteration then writes checkpoint_path, when set).
  bool checkpoint_iteration(int iteration) const;
  // The learning rate of the update whose losses the last IterationRecord holds (PpoDef::lr,
  // decayed linearly over the run's iterations with lr_anneal): its own iteration's, or with
  // overlap the previous iteration's (0 when the record holds no update: overlap's first
  // iteration of a process).
  double record_learning_rate() const;

  const learn::Learner& learner() const;
  learn::LcfDist lcf() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The seed of the run that wrote a checkpoint, from its trainer state (Learner::load's `extra`):
// written since starling-trainer-3; nullopt for older checkpoints.
std::optional<std::uint64_t> trainer_state_seed(const std::string& state_text);

}  // namespace starling
