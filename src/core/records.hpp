// core: the rows Starling records. Produced by env/attack/learn, persisted by store.
// Plain data only; docs/results-schema.md documents each field as a column.
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace starling {

// One agent's life from spawn to its outcome (SPEC section 7).
struct AgentEpisodeRecord {
  int iteration = -1;             // training iteration it ended in; -1 outside training
  int env_episode = 0;            // 0-based env episode within the run
  std::int64_t agent_id = -1;     // unique within the env episode
  int spawn_index = -1;           // 0-based spawn order within the env episode
  bool is_target = false;         // was an attack target during this agent-episode
  EpisodeOutcome outcome = EpisodeOutcome::Timeout;
  double episode_return = 0.0;    // undiscounted sum of the agent's own rewards
  int length_steps = 0;           // env steps the agent acted
  double distance_m = 0.0;        // path length driven
  double route_progress_m = 0.0;  // its credited position along its route line at the end (m)
  double spawn_s_m = 0.0;         // its position along its route line at spawn (m); the credited
                                  // progress route_progress_m - spawn_s_m never exceeds distance_m
  int attacked_steps = 0;         // steps on which its action was replaced by the attacker
  int steps_near_attacker = 0;    // steps it was a neighbour of a triggered attacker
  std::string spawn_lane;         // SUMO lane id it spawned on
  std::string exit_edge;          // SUMO edge id of its destination
  int spawn_step = 0;             // env step it spawned at
  double end_x_m = 0.0, end_y_m = 0.0;  // footprint centre on its last step (SUMO net frame)
  std::string end_place;          // lane id, else junction id, where it ended; "" = off every lane
  std::string crash_with;         // for a crash: "agent", "wreck" or "background"; else ""
};

// One triggered attack step (SPEC section 6): the attacker replaced the target's action.
struct AttackStepRecord {
  int env_episode = 0;
  int step = 0;
  std::int64_t target_agent = -1;
  int neighbour_count = 0;
  Action mean_neighbour_action;  // mean of the neighbours' proposed actions this step
  Action clean_action;           // the target's own proposed action
  Action applied_action;         // what the simulator executed
};

// One live agent at one env step, recorded on request (`--record-trajectories` of eval and
// simulate; training never records them): where it was when it acted, what it executed, and the
// attack flags of that step. Filled by the seam.
struct TrajectoryRecord {
  int env_episode = 0;
  int step = 0;                   // the env step being executed, numbered as attack_steps.step (1 = first)
  std::int64_t agent_id = -1;
  double x_m = 0.0, y_m = 0.0;    // footprint centre at the start of the step (SUMO net frame)
  double heading_rad = 0.0;       // world frame, counter-clockwise from +x
  double speed_mps = 0.0;
  Action action;                  // what the simulator executed this step (the attacker's, if attacked)
  bool is_target = false;         // is or was an attack target in this env episode, as of this step
  bool attacked = false;          // its action was replaced by the attacker this step
  int neighbour_count = 0;        // other live agents strictly within the attack radius (the env's
                                  // neighbour radius without an attacker), centre to centre
};

// `starling detect` (docs/defence.md): one trajectories row as the detectors read it, with the
// action the car's policy proposed on the step when the attacker replaced it (attack_steps.clean_*,
// joined on env_episode, step and target_agent = agent_id).
struct SampledTrajectoryRecord {
  TrajectoryRecord row;
  bool has_clean = false;  // an attack_steps row exists for this car and step
  Action clean;            // its clean action (meaningful when has_clean)
};

// One detector's scores of one run, as `starling detect` writes them (detector_runs,
// detector_cars, detector_steps; docs/results-schema.md).
struct DetectorCarRecord {
  int env_episode = 0;
  std::int64_t agent_id = -1;
  double score = 0.0;       // the largest step score of the agent-episode (0 when none was scored)
  int steps = 0;            // its steps scored (those with a next pose)
  bool attacked = false;    // ground truth: any of its steps attacked
  bool is_target = false;   // ground truth: an attack target in the env episode
};
struct DetectorStepRecord {
  int env_episode = 0;
  int step = 0;             // trajectories.step
  std::int64_t agent_id = -1;
  double score = 0.0;
};
struct DetectorScores {
  std::string detector;     // "neighbour" or "action"
  std::string settings;     // the detector's resolved parameters, `key = value` lines
  std::vector<DetectorCarRecord> cars;
  std::vector<DetectorStepRecord> steps;  // scored steps only
};

// One training iteration (filled by the learning layer).
struct IterationRecord {
  int iteration = 0;
  std::int64_t env_steps = 0;      // cumulative
  std::int64_t agent_steps = 0;    // cumulative
  int agent_episodes = 0;          // ended in this iteration
  double success_rate = 0.0, crash_rate = 0.0, out_rate = 0.0, timeout_rate = 0.0;
  double mean_return = 0.0;
  double policy_loss = 0.0, value_loss = 0.0, entropy = 0.0;
  double approx_kl = 0.0, clip_fraction = 0.0, explained_variance = 0.0;
  double kl_coeff = 0.0;  // the KL penalty's weight during the update (0 = off)
  double lcf_mean = 0.0, lcf_std = 0.0;  // CoPO only; 0 otherwise
  double mean_active_agents = 0.0;  // live agents after each env step, averaged over the iteration
  double mean_wrecks = 0.0;         // crashed / out / timed-out cars still standing, likewise
  std::int64_t flagged_transitions = 0;  // --defence drop-flagged: this iteration's transitions left out of the update
  double agent_steps_per_s = 0.0;
  double sim_s = 0.0, inference_s = 0.0, update_s = 0.0;  // wall time split of this iteration
};

}  // namespace starling
