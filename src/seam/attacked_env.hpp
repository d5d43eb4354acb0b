// seam: the two-half step where the attacker sits (MuJoCo's step1/step2 idea). The policy or a
// scripted driver proposes an action for every live agent; the attacker, given only a
// BlackBoxView built here from what the simulator exposes, may replace the targets' actions; the
// environment executes. This layer also decides what the training data records for each agent
// (executed or intended action) and completes agent-episode records with the attack fields.
#pragma once

#include "attack/attacker.hpp"
#include "env/environment.hpp"
#include "geom/neighbour_grid.hpp"

#include <functional>
#include <span>
#include <vector>

namespace starling {

class AttackedEnv {
 public:
  // attacker may be null: no attacker at all (not even benign trigger logging).
  AttackedEnv(Environment& env, Attacker* attacker);

  void reset(int episode, StepBatch& out);
  // proposed has one entry per batch row; entries of rows that are not alive are ignored.
  // recorded receives, per alive row, the action the agent's transition records.
  void step(std::span<const Action> proposed, StepBatch& out, std::span<Action> recorded);

  // Environment::truncate_episode with the attack fields filled in: finished() holds every live
  // agent's agent-episode, ended as a timeout; attack_log() is empty.
  void truncate_episode();

  Environment& env() { return env_; }
  const Environment& env() const { return env_; }
  std::span<const Action> executed() const { return executed_by_row_; }
  // Agent-episodes that ended in the last step, with is_target / attacked / near-attacker filled.
  std::span<const AgentEpisodeRecord> finished() const { return finished_; }
  // Attack rows of the last step (triggered target steps).
  std::span<const AttackStepRecord> attack_log() const { return log_; }
  // Trajectories: with a sink set, every step() hands it one TrajectoryRecord per live agent
  // (its pose at the start of the step, the executed action, target / attacked / neighbour
  // count) before the environment executes. An empty sink (the default) records nothing.
  using TrajectorySink = std::function<void(std::span<const TrajectoryRecord>)>;
  void set_trajectory_sink(TrajectorySink sink) { trajectory_sink_ = std::move(sink); }
  // Wall time spent building black-box views and running the attacker, since construction.
  double attacker_seconds() const { return attacker_seconds_; }

 private:
  struct RowStats {
    std::int64_t agent_id = -1;
    int attacked_steps = 0;
    int steps_near_attacker = 0;
    bool target = false;
  };
  RowStats& stats(int row, std::int64_t agent_id);
  void complete_finished();  // finished_ = the env's ended agent-episodes with the attack fields
  void record_trajectory();  // the step's rows to trajectory_sink_ (before the env executes)

  Environment& env_;
  Attacker* attacker_;
  double attacker_seconds_ = 0;
  std::vector<Action> executed_by_row_;
  std::vector<RowStats> row_stats_;
  std::vector<AgentEpisodeRecord> finished_;
  std::vector<AttackStepRecord> log_;
  TrajectorySink trajectory_sink_;
  std::vector<TrajectoryRecord> trajectory_;
  // scratch for the view
  std::vector<CarState> cars_;
  std::vector<Action> dense_proposed_, dense_executed_;
  std::vector<Vec2> positions_;
  std::vector<int> offsets_, indices_;
  NeighbourGrid grid_;
};

}  // namespace starling
