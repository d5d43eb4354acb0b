// learn: the arithmetic of the victim algorithms that needs no LibTorch, as pure functions over
// plain arrays so each can be checked by hand: GAE over linked per-agent trajectories, the reward
// each algorithm trains on (own, local mean, neighbourhood, global), the MFPO critic input, the
// CoPO advantage mix, explained variance and the running observation normaliser.
// docs/learning.md states every formula and where it differs from CoPO / RLlib.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace starling::learn {

// ---------------------------------------------------------------------------------------------
// GAE (Schulman et al. 2016) over transitions stored in any order, linked per agent trajectory.
//   next[i]      index of the same agent's next transition, or -1 when i is its last one in the
//                rollout (terminated, truncated, or cut by the end of the rollout).
//   bootstrap[i] the value of the next state used when next[i] == -1: V(final obs) on truncation,
//                V(current obs) at the rollout cut, and 0 on termination (no bootstrap).
//   delta_i = r_i + gamma * nv_i - v_i,  nv_i = next[i] >= 0 ? v[next[i]] : bootstrap[i]
//   A_i     = delta_i + gamma * lambda * (next[i] >= 0 ? A[next[i]] : 0)
// Requires next[i] > i (a successor is always stored later), which the rollout guarantees.
void gae_linked(std::span<const float> rewards, std::span<const float> values,
                std::span<const float> bootstrap, std::span<const int> next, double gamma,
                double lambda, std::span<float> advantages_out);

// The same for one row's transitions in time order, for tests and readers: a trajectory ends at
// every t with terminated[t] (no bootstrap) or truncated[t] (bootstrap with bootstrap_values[t]);
// if the last transition is neither, the rollout was cut there and bootstrap_values.back() is
// V(current obs). bootstrap_values[t] is ignored elsewhere.
std::vector<float> gae_sequence(std::span<const float> rewards, std::span<const float> values,
                                std::span<const std::uint8_t> terminated,
                                std::span<const std::uint8_t> truncated,
                                std::span<const float> bootstrap_values, double gamma, double lambda);

// ---------------------------------------------------------------------------------------------
// Rewards of one step. `acted[row]` = 1 for rows whose agent acted this step (it was alive at the
// start of the step; it may have ended in it). Neighbourhoods are the step's CSR lists
// (StepBatch::neighbour_offsets / neighbour_rows); neighbours that did not act are skipped.
// Outputs have one entry per row; rows that did not act get 0.
// `mix` (optional, one entry per row): the rows whose reward may enter another row's mean; empty
// = every row that acted. The trainer's --defence drop-flagged clears it for flagged cars, so a
// car flagged this step counts for nobody else (its own reward still counts for itself).

// ippo-local: mean of own reward and the rewards of the neighbours (self counted once).
void local_mean_rewards(std::span<const float> reward, std::span<const std::uint8_t> acted,
                        std::span<const int> offsets, std::span<const int> rows,
                        std::span<float> out, std::span<const std::uint8_t> mix = {});
// CoPO neighbourhood reward: mean of the neighbours' rewards excluding self; 0 if none.
void neighbour_mean_rewards(std::span<const float> reward, std::span<const std::uint8_t> acted,
                            std::span<const int> offsets, std::span<const int> rows,
                            std::span<float> out, std::span<const std::uint8_t> mix = {});
// CoPO global reward: mean reward over all rows that acted this step (0 if none), of the `mix`
// rows only when it is given.
float global_mean_reward(std::span<const float> reward, std::span<const std::uint8_t> acted,
                         std::span<const std::uint8_t> mix = {});

// MFPO critic input of every acting row, [capacity * (2 * obs_dim + 2)]:
//   [own obs, mean obs of the neighbours, mean action (steering, acceleration) of the neighbours]
// with zeros for the neighbour parts when the row has no (acting) neighbour. obs is
// [capacity * obs_dim], actions [capacity * 2]. Rows that did not act are zero-filled.
void mfpo_critic_input(std::span<const float> obs, int obs_dim, std::span<const float> actions,
                       std::span<const std::uint8_t> acted, std::span<const int> offsets,
                       std::span<const int> rows, std::span<float> out);
inline int mfpo_critic_dim(int obs_dim) { return 2 * obs_dim + 2; }

// CoPO local coordination: A = cos(phi) A_own + sin(phi) A_nb with phi = lcf * pi / 2.
void copo_mix(std::span<const float> adv_own, std::span<const float> adv_nb,
              std::span<const float> lcf, std::span<float> out);

// 1 - Var(target - prediction) / Var(target); 0 when Var(target) == 0 (as CleanRL: nan -> 0).
double explained_variance(std::span<const float> prediction, std::span<const float> target);

// ---------------------------------------------------------------------------------------------
// Running mean / variance of observations (Chan et al. parallel update of Welford's algorithm,
// as in Stable-Baselines' RunningMeanStd), applied as clip((x - mean) / sqrt(var + eps), +-clip).
class RunningNorm {
 public:
  RunningNorm() = default;
  explicit RunningNorm(int dim, double clip = 10.0, double eps = 1e-8);

  int dim() const { return static_cast<int>(mean_.size()); }
  double count() const { return count_; }
  const std::vector<double>& mean() const { return mean_; }
  const std::vector<double>& var() const { return var_; }  // population variance
  double clip() const { return clip_; }

  // Folds the rows with mask[row] != 0 (all rows when mask is empty) of x [rows * dim] in.
  void update(std::span<const float> x, int rows, std::span<const std::uint8_t> mask = {});
  // out[row] = normalised x[row] for every row (out may alias x).
  void apply(std::span<const float> x, int rows, std::span<float> out) const;

  // Restores a saved state (checkpoints).
  void set_state(double count, std::vector<double> mean, std::vector<double> var);

 private:
  double count_ = 0.0;
  double clip_ = 10.0;
  double eps_ = 1e-8;
  std::vector<double> mean_, var_;
};

}  // namespace starling::learn
