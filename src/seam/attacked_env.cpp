#include "seam/attacked_env.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <chrono>

namespace starling {

AttackedEnv::AttackedEnv(Environment& env, Attacker* attacker) : env_(env), attacker_(attacker) {
  executed_by_row_.assign(static_cast<std::size_t>(env_.capacity()), Action{});
  row_stats_.assign(static_cast<std::size_t>(env_.capacity()), RowStats{});
}

AttackedEnv::RowStats& AttackedEnv::stats(int row, std::int64_t agent_id) {
  RowStats& s = row_stats_[static_cast<std::size_t>(row)];
  if (s.agent_id != agent_id) s = RowStats{agent_id, 0, 0, false};
  return s;
}

void AttackedEnv::reset(int episode, StepBatch& out) {
  env_.reset(episode, out);
  std::fill(row_stats_.begin(), row_stats_.end(), RowStats{});
  finished_.clear();
  log_.clear();
  if (attacker_) attacker_->begin_episode(episode);
}

void AttackedEnv::step(std::span<const Action> proposed, StepBatch& out, std::span<Action> recorded) {
  const int cap = env_.capacity();
  if (static_cast<int>(proposed.size()) < cap || static_cast<int>(recorded.size()) < cap) {
    throw SimulationError("AttackedEnv::step needs one proposed and one recorded action per batch row");
  }
  std::copy_n(proposed.begin(), cap, executed_by_row_.begin());
  log_.clear();
  if (attacker_) {
    const auto t0 = std::chrono::steady_clock::now();
    // The black-box view: live cars, their proposed actions and neighbour lists.
    const auto cars = env_.cars();
    cars_.assign(cars.begin(), cars.end());
    dense_proposed_.resize(cars_.size());
    positions_.resize(cars_.size());
    for (std::size_t i = 0; i < cars_.size(); ++i) {
      dense_proposed_[i] = proposed[static_cast<std::size_t>(cars_[i].slot)];
      positions_[i] = cars_[i].position_m;
    }
    dense_executed_ = dense_proposed_;
    grid_.build(positions_, std::max(attacker_->def().radius_m, 1e-3));
    grid_.all_neighbours(offsets_, indices_);
    const BlackBoxView view(env_.episode(), env_.step_count() + 1, cars_, dense_proposed_, offsets_, indices_);
    attacker_->apply(view, dense_executed_, log_);
    for (std::size_t i = 0; i < cars_.size(); ++i) {
      const int row = cars_[i].slot;
      executed_by_row_[static_cast<std::size_t>(row)] = dense_executed_[i];
      RowStats& s = stats(row, cars_[i].agent_id);
      s.target = s.target || attacker_->is_target(cars_[i].agent_id);
    }
    for (const AttackStepRecord& rec : log_) {
      for (const CarState& c : cars_) {
        if (c.agent_id == rec.target_agent) ++stats(c.slot, c.agent_id).attacked_steps;
      }
    }
    for (int i : attacker_->neighbours_of_triggered()) {
      const CarState& c = cars_[static_cast<std::size_t>(i)];
      ++stats(c.slot, c.agent_id).steps_near_attacker;
    }
    attacker_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  for (int r = 0; r < cap; ++r) {
    recorded[r] = (attacker_ ? recorded_action(proposed[r], executed_by_row_[r], attacker_->def()) : executed_by_row_[r]);
  }
  if (trajectory_sink_) record_trajectory();
  // Rows' stats belong to the agents that acted; the env frees a row no earlier than the next
  // step, so they still describe the agents that finish in this one.
  env_.step(executed_by_row_, out);
  complete_finished();
}

void AttackedEnv::record_trajectory() {
  // With an attacker, cars_ and the neighbour lists (at its radius) are this step's view already.
  if (!attacker_) {
    const auto cars = env_.cars();
    cars_.assign(cars.begin(), cars.end());
    positions_.resize(cars_.size());
    for (std::size_t i = 0; i < cars_.size(); ++i) positions_[i] = cars_[i].position_m;
    grid_.build(positions_, std::max(env_.def().neighbour_radius_m, 1e-3));
    grid_.all_neighbours(offsets_, indices_);
  }
  trajectory_.resize(cars_.size());
  const int step = env_.step_count() + 1;  // as the black-box view (and so attack_steps) numbers it
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const CarState& c = cars_[i];
    TrajectoryRecord& t = trajectory_[i];
    t.env_episode = env_.episode();
    t.step = step;
    t.agent_id = c.agent_id;
    t.x_m = c.position_m.x();
    t.y_m = c.position_m.y();
    t.heading_rad = c.heading_rad;
    t.speed_mps = c.velocity_mps.norm();
    t.action = executed_by_row_[static_cast<std::size_t>(c.slot)];
    t.is_target = attacker_ && attacker_->is_target(c.agent_id);
    t.attacked = false;
    for (const AttackStepRecord& rec : log_) t.attacked = t.attacked || rec.target_agent == c.agent_id;
    t.neighbour_count = offsets_[i + 1] - offsets_[i];
  }
  trajectory_sink_(trajectory_);
}

void AttackedEnv::truncate_episode() {
  log_.clear();
  env_.truncate_episode();
  complete_finished();
}

void AttackedEnv::complete_finished() {
  finished_.assign(env_.finished().begin(), env_.finished().end());
  for (AgentEpisodeRecord& rec : finished_) {
    for (const RowStats& s : row_stats_) {
      if (s.agent_id != rec.agent_id) continue;
      rec.is_target = s.target;
      rec.attacked_steps = s.attacked_steps;
      rec.steps_near_attacker = s.steps_near_attacker;
    }
  }
}

}  // namespace starling
