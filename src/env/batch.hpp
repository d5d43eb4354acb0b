// env: the caller-owned buffers one environment step reads and writes (EnvPool style).
// Rows are "slots": a slot holds one agent from its spawn to the step its agent-episode ends.
// A slot freed at step t is reused no earlier than step t+1, so a terminal row is never
// overwritten by a new agent in the same step. One shared policy sees all rows as one batch.
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <vector>

namespace starling {

struct StepBatch {
  int capacity = 0;  // rows
  int obs_dim = 0;   // columns of obs

  // [capacity * obs_dim], row-major. For a live agent: its observation now (its next state).
  // For an agent whose agent-episode ended this step: its final observation (for bootstrapping).
  std::vector<float> obs;
  std::vector<std::int64_t> agent_id;  // [capacity]; -1 = empty slot
  std::vector<std::uint8_t> alive;     // [capacity]; 1 = this agent must act on the next step
  std::vector<std::uint8_t> spawned;   // [capacity]; 1 = agent appeared at this step (first obs)
  std::vector<float> reward;           // [capacity]; reward of the step just taken
  std::vector<std::uint8_t> terminated;  // [capacity]; success, crash or out (no bootstrap)
  std::vector<std::uint8_t> truncated;   // [capacity]; timeout or episode cut (bootstrap)
  std::vector<std::int8_t> outcome;      // [capacity]; EpisodeOutcome when ended, else -1

  // Neighbourhood of each row after this step, at the env's neighbour radius, over the agents
  // still active after it (CoPO's rule: a car that ended in this step is nobody's neighbour and
  // has an empty list itself): CSR lists of row indices, nearest first.
  std::vector<int> neighbour_offsets;  // [capacity + 1]
  std::vector<int> neighbour_rows;

  void resize(int capacity_rows, int obs_columns);
  void clear_step_fields();
  float* obs_row(int row) { return obs.data() + static_cast<std::size_t>(row) * obs_dim; }
  const float* obs_row(int row) const { return obs.data() + static_cast<std::size_t>(row) * obs_dim; }
};

}  // namespace starling
