// store: the read-only queries of `starling report` (src/report computes the statistics), of
// `starling runs` (the listing of runs and episodes) and of `starling replay` (a run and its
// trajectories). Opens a run store read-only (schema version 4 or 5: a version-4 store is one
// without detector scores, and is not upgraded), refuses a file that is not one, and returns
// plain structs; it never writes.
#pragma once

#include "store/run_store.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace starling {

// A train or eval run as the report sees it.
struct ReportRun {
  std::int64_t run_id = 0;
  std::string command, scenario, algorithm, attack, status, git_commit;
  std::string run_name, config_ini;  // runs.run_name ("" when unnamed) and the resolved configuration
  std::uint64_t seed = 0;
  int last_iteration = 0;  // MAX(iterations.iteration); 0 when the run has no iterations (eval)
  std::int64_t env_steps = 0;  // MAX(iterations.env_steps): env steps trained; 0 without iterations
};

struct OutcomeCounts {
  std::int64_t episodes = 0, success = 0, crash = 0, out = 0, timeout = 0;
};

// Agent-episodes of one run, victims (is_target = 0) and targets (is_target = 1) apart.
struct RunOutcomes {
  OutcomeCounts victims, targets;
};

// How much the attack touched one run (all of it, not a window).
struct RunExposure {
  std::int64_t triggered_steps = 0;        // attack_steps rows
  std::int64_t target_steps = 0;           // SUM(length_steps) of target agent-episodes
  std::int64_t agent_steps = 0;            // transitions trained on: MAX(iterations.agent_steps),
                                           // or SUM(length_steps) of all agent-episodes for a run without iterations
  std::int64_t victim_episodes = 0;        // agent-episodes with is_target = 0
  std::int64_t victims_near_attacker = 0;  // of those, steps_near_attacker > 0
};

// One training iteration's point of a learning curve (iterations table, target included).
struct CurvePoint {
  int iteration = 0;
  std::int64_t env_steps = 0;
  double success_rate = 0.0;
};

// A run of any command as `starling runs` lists it.
struct RunListing {
  std::int64_t run_id = 0;
  std::string run_name, command, scenario, algorithm, attack, status, started_at;
  std::uint64_t seed = 0;
  int iterations = 0;            // MAX(iterations.iteration), 0 without iterations
  std::int64_t env_steps = 0;    // train: MAX(iterations.env_steps); otherwise 0
  std::int64_t episodes = 0;     // distinct env episodes with agent-episodes recorded
  bool has_success = false;      // train: the last iteration's success rate (every agent, target included);
  double success = 0;            // eval/simulate: the victims' success share over all agent-episodes
  std::int64_t triggered_steps = 0;     // attack_steps rows
  std::int64_t recorded_episodes = 0;   // env episodes with trajectories
};

// One env episode of a run: its agent-episodes' outcomes and the attack's steps in it.
struct EpisodeListing {
  std::int64_t env_episode = 0;
  int iteration = 0;            // the training iteration it ended in (-1 outside training)
  OutcomeCounts victims;        // is_target = 0
  std::string target_outcomes;  // the targets' outcomes, comma-separated ("" without targets)
  std::int64_t triggered_steps = 0;
  bool trajectories = false;    // recorded (replay can draw it)
};

// One run's row, without its records (`starling runs --follow` polls it).
struct RunHead {
  std::int64_t run_id = 0;
  std::string run_name, command, scenario, algorithm, attack, status, config_ini;
  std::uint64_t seed = 0;
};

// A run scored by `starling detect` with one detector (detector_runs joined with runs).
struct DetectionRun {
  std::int64_t run_id = 0;
  std::string command, scenario, algorithm, attack, status, run_name, config_ini;
  std::uint64_t seed = 0;
  std::string detector, settings, scored_at;
};

// One detector's scores of one run with their ground truth: per car (detector_cars.attacked) and
// per scored step (the attacked flag of its trajectories row).
struct DetectionScores {
  std::vector<double> car_scores;
  std::vector<std::uint8_t> car_attacked;
  std::vector<double> step_scores;
  std::vector<std::uint8_t> step_attacked;
};

class ReportReader {
 public:
  // Opens path read-only. InputError when it does not exist or is not a Starling run store of
  // this build's schema version, naming the file and what to do.
  explicit ReportReader(const std::string& path);
  ~ReportReader();
  ReportReader(const ReportReader&) = delete;
  ReportReader& operator=(const ReportReader&) = delete;

  // Every train and eval run (any status), by run_id.
  std::vector<ReportRun> runs();
  // Outcomes of the run's agent-episodes with iteration >= first_iteration (-1: all of them).
  RunOutcomes outcomes(std::int64_t run_id, int first_iteration);
  RunExposure exposure(std::int64_t run_id);
  // The run's iterations, by iteration.
  std::vector<CurvePoint> curve(std::int64_t run_id);
  // Every run of every command, by run_id.
  std::vector<RunListing> listing();
  // The env episodes of one run, by env_episode; InputError when the store has no such run.
  std::vector<EpisodeListing> episodes(std::int64_t run_id);
  // The run row of run_id; nullopt when the store has none.
  std::optional<RunHead> run_head(std::int64_t run_id);
  // The run_id the next run begun in this store gets (SQLite's rowid rule for runs.run_id, an
  // INTEGER PRIMARY KEY: one above the largest; 1 in an empty store), as long as no other process
  // begins one first.
  std::int64_t next_run_id();
  // The run's row (replay), or nullopt when the store has no such run.
  std::optional<StoredRun> find_run(std::int64_t run_id);
  // One env episode's recorded trajectories, by step and agent.
  std::vector<TrajectoryRecord> trajectory(std::int64_t run_id, int env_episode);
  // Every (run, detector) scored, by run_id then detector; empty in a version-4 store (which has
  // no detector tables).
  std::vector<DetectionRun> detection_runs();
  // The scores of one run and detector, cars by (env_episode, agent_id), steps by (env_episode,
  // step, agent_id). SimulationError when a scored step has no trajectories row (a damaged store).
  DetectionScores detection_scores(std::int64_t run_id, const std::string& detector);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace starling
