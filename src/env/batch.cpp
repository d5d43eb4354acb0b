#include "env/batch.hpp"

#include <algorithm>

namespace starling {

void StepBatch::resize(int capacity_rows, int obs_columns) {
  capacity = capacity_rows;
  obs_dim = obs_columns;
  const auto n = static_cast<std::size_t>(capacity_rows);
  obs.assign(n * static_cast<std::size_t>(obs_columns), 0.0f);
  agent_id.assign(n, -1);
  alive.assign(n, 0);
  spawned.assign(n, 0);
  reward.assign(n, 0.0f);
  terminated.assign(n, 0);
  truncated.assign(n, 0);
  outcome.assign(n, -1);
  neighbour_offsets.assign(n + 1, 0);
  neighbour_rows.clear();
}

void StepBatch::clear_step_fields() {
  std::fill(spawned.begin(), spawned.end(), std::uint8_t{0});
  std::fill(reward.begin(), reward.end(), 0.0f);
  std::fill(terminated.begin(), terminated.end(), std::uint8_t{0});
  std::fill(truncated.begin(), truncated.end(), std::uint8_t{0});
  std::fill(outcome.begin(), outcome.end(), std::int8_t{-1});
  std::fill(neighbour_offsets.begin(), neighbour_offsets.end(), 0);
  neighbour_rows.clear();
}

}  // namespace starling
