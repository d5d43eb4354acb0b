// learn: rollout storage for one training iteration, keyed by batch row (slot).
// Agents come and go: a row holds one agent from its spawn to the end of its agent-episode, and
// then possibly another agent. Each agent's transitions form one trajectory, linked by index in
// arrival order, so GAE runs over the flat store (learn/ppo_math.hpp: gae_linked) without
// regrouping. A trajectory ends on termination (no bootstrap), on truncation (bootstrap with
// V(final obs)) or at the rollout cut (bootstrap with V(current obs)).
// Values may be given with each transition, or left to the learner: the trainer stores the
// critic inputs (and, at truncations and the cut, the next critic input) and Learner::complete
// evaluates them all in a few large batches before the update (docs/learning.md section 5).
// Value "heads": 1 for ippo / ippo-local / mfpo (own or central value), 3 for copo
// (own, neighbourhood, global); each head has its own reward, value, gamma, advantage and return.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace starling::learn {

class Rollout {
 public:
  Rollout(int policy_dim, int critic_dim, int heads);

  int policy_dim() const { return policy_dim_; }
  int critic_dim() const { return critic_dim_; }
  int heads() const { return heads_; }
  std::size_t size() const { return logp_.size(); }
  void clear();

  // Appends the transition of the agent in `row`: the observation the policy saw, the critic's
  // input, the recorded action (the unclipped sample, or the action the attacker applied) and its
  // log-probability under the acting policy, the value and reward of every head, and the agent's
  // LCF (CoPO; 0 otherwise). The row's previous transition, if its trajectory is open, must be of
  // the same agent (SimulationError otherwise).
  // `values` empty: the values are pending (set_values). A rollout holds either kind only.
  // keep = false (the trainer's --defence drop-flagged): the transition links its trajectory and
  // enters GAE like any other, and drop_unkept() then leaves it out of the update.
  void add(int row, std::int64_t agent_id, std::span<const float> policy_obs,
           std::span<const float> critic_obs, const std::array<float, 2>& action, float logp,
           std::span<const float> values, std::span<const float> rewards, float lcf = 0.0f, bool keep = true);

  // Ends the open trajectory of the agent in `row` after its last transition. On termination the
  // bootstrap is 0 and bootstrap_values is ignored (may be empty); otherwise (truncation, cut)
  // bootstrap_values[head] = V(next obs).
  void end(int row, bool terminated, std::span<const float> bootstrap_values);
  // Ends it by truncation or cut with V(next obs) pending: next_critic_obs is that observation's
  // critic input, evaluated by set_values.
  void end_pending(int row, std::span<const float> next_critic_obs);

  // Pending values: true once a transition was added without values, until set_values.
  bool values_pending() const { return pending_; }
  // The critic inputs of the pending bootstraps, [bootstrap_count() * critic_dim], in end order.
  std::span<const float> bootstrap_critic_obs() const { return boot_obs_; }
  std::size_t bootstrap_count() const { return boot_index_.size(); }
  // Sets every pending value: values [size() * heads] (row-major, transition by transition) of
  // the critic inputs critic_obs(), bootstrap [bootstrap_count() * heads] of bootstrap_critic_obs().
  void set_values(std::span<const float> values, std::span<const float> bootstrap);
  bool open(int row) const;
  std::vector<int> open_rows() const;  // rows whose trajectory still needs an end (for the cut)

  // Advantages and returns (A + V) of every head; gammas has heads() entries. Every trajectory
  // must have been ended (SimulationError otherwise).
  void finish(std::span<const double> gammas, double lambda);
  // After finish: removes the transitions added with keep = false from every per-transition array
  // (their advantages and returns were computed with them in place; the update never sees them).
  // Returns how many it removed; removing none leaves the rollout untouched. The trajectory links
  // (next(), ended()) of the compacted rollout point at kept transitions only (-1 where the
  // successor was removed); nothing after the update reads them.
  std::size_t drop_unkept();
  std::size_t unkept() const { return unkept_; }  // transitions added with keep = false since clear()

  std::span<const float> policy_obs() const { return policy_obs_; }   // [size * policy_dim]
  std::span<const float> critic_obs() const { return critic_obs_; }   // [size * critic_dim]
  std::span<const float> actions() const { return actions_; }         // [size * 2]
  std::span<const float> logp() const { return logp_; }
  std::span<const float> lcf() const { return lcf_; }
  std::span<const float> values(int head) const { return values_[static_cast<std::size_t>(head)]; }
  std::span<const float> rewards(int head) const { return rewards_[static_cast<std::size_t>(head)]; }
  std::span<const float> bootstrap(int head) const { return bootstrap_[static_cast<std::size_t>(head)]; }
  std::span<const float> advantages(int head) const { return adv_[static_cast<std::size_t>(head)]; }
  std::span<const float> returns(int head) const { return ret_[static_cast<std::size_t>(head)]; }
  std::span<const int> next() const { return next_; }
  std::span<const int> rows() const { return row_; }
  std::span<const std::uint8_t> ended() const { return ended_; }

 private:
  int policy_dim_, critic_dim_, heads_;
  std::vector<float> policy_obs_, critic_obs_, actions_, logp_, lcf_;
  std::vector<std::vector<float>> values_, rewards_, bootstrap_, adv_, ret_;
  std::vector<int> next_, row_;
  std::vector<std::int64_t> agent_;
  std::vector<std::uint8_t> ended_;  // 1 = last transition of its trajectory (terminated/truncated/cut)
  std::vector<std::uint8_t> keep_;   // 0 = left out of the update (drop_unkept)
  std::size_t unkept_ = 0;
  bool finished_ = false;
  std::vector<int> open_last_;       // per row: index of the open trajectory's last transition, -1
  bool pending_ = false, given_ = false;  // values pending / given with the transitions
  std::vector<float> boot_obs_;      // pending bootstraps: next critic inputs, and
  std::vector<int> boot_index_;      // the transition each one ends
};

}  // namespace starling::learn
