// learn: ippo, independent PPO. Every agent learns from its own reward; one value net on the
// policy's own observation; the advantage in the surrogate is A_own (docs/learning.md section 3).
#include "learn/algorithm.hpp"

#include <algorithm>

namespace starling::learn {
namespace {

void own_reward(const StepView& step, std::span<float> out, std::vector<float>&) {
  std::copy(step.reward.begin(), step.reward.end(), out.begin());
}

}  // namespace

const AlgorithmSpec& ippo_algorithm() {
  static const AlgorithmSpec spec{
      .name = "ippo",
      .summary = "own reward; one value net on the policy obs; advantage A_own",
      .uses_neighbourhoods = false,
      .heads = 1,
      .gammas = own_gamma,
      .rewards = own_reward,
      .critic_dim = policy_sized_critic,
      .critic_input = nullptr,
      .update = ppo_update,
  };
  return spec;
}

}  // namespace starling::learn
