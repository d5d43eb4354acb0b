// learn: ippo-local, CoPO's "maximise local reward" IPPO. Every agent learns from the mean of its
// own and its neighbours' rewards (self counted once; own alone when it has none); otherwise as
// ippo: one value net on the policy obs, advantage A_local (docs/learning.md section 3).
#include "learn/algorithm.hpp"
#include "learn/ppo_math.hpp"

namespace starling::learn {
namespace {

void local_reward(const StepView& step, std::span<float> out, std::vector<float>&) {
  local_mean_rewards(step.reward, step.acted, step.offsets, step.rows, out, step.mix);
}

}  // namespace

const AlgorithmSpec& ippo_local_algorithm() {
  static const AlgorithmSpec spec{
      .name = "ippo-local",
      .summary = "mean of own and neighbours' rewards; one value net on the policy obs; advantage A_local",
      .uses_neighbourhoods = true,
      .heads = 1,
      .gammas = own_gamma,
      .rewards = local_reward,
      .critic_dim = policy_sized_critic,
      .critic_input = nullptr,
      .update = ppo_update,
  };
  return spec;
}

}  // namespace starling::learn
