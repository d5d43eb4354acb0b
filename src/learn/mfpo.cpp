// learn: mfpo, mean-field PPO (CoPO's ccppo, fuse_mode "mf"). Own reward; one central value net
// on [own obs, mean neighbour obs, mean neighbour executed action] (zeros when the agent has no
// neighbour); advantage A_central (docs/learning.md section 3).
#include "learn/algorithm.hpp"
#include "learn/ppo_math.hpp"

#include <algorithm>

namespace starling::learn {
namespace {

void own_reward(const StepView& step, std::span<float> out, std::vector<float>&) {
  std::copy(step.reward.begin(), step.reward.end(), out.begin());
}

int mean_field_dim(int obs_dim, int) { return mfpo_critic_dim(obs_dim); }

void mean_field_input(std::span<const float> obs, int obs_dim, std::span<const float> executed, const StepView& step,
                      std::span<float> out) {
  mfpo_critic_input(obs, obs_dim, executed, step.acted, step.offsets, step.rows, out);
}

}  // namespace

const AlgorithmSpec& mfpo_algorithm() {
  static const AlgorithmSpec spec{
      .name = "mfpo",
      .summary = "own reward; one central value net on [own obs, mean neighbour obs, mean neighbour action]",
      .uses_neighbourhoods = true,
      .heads = 1,
      .gammas = own_gamma,
      .rewards = own_reward,
      .critic_dim = mean_field_dim,
      .critic_input = mean_field_input,
      .update = ppo_update,
  };
  return spec;
}

}  // namespace starling::learn
