// learn: what makes one victim algorithm, as one description (AlgorithmSpec) per algorithm, each in
// a file of its own (ippo.cpp, ippo_local.cpp, mfpo.cpp, copo.cpp), listed in one registry
// (algorithm_registry.cpp). The trainer and the learner hold no `algorithm == X` branch: they ask
// the description for the policy's extra input, the critic input, the value heads (their rewards
// and gammas) and the update. Adding an algorithm = one new file defining `const AlgorithmSpec&
// NAME_algorithm()` plus one line in the registry. No LibTorch here: an update function that
// needs it includes learn/learner_core.hpp in its own file.
#pragma once

#include "learn/settings.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace starling::learn {

class Rollout;
struct LearnerCore;  // the learner's networks and optimisers (learn/learner_core.hpp, LibTorch)

// One env step as the reward and critic functions see it, over every batch row.
struct StepView {
  std::span<const float> reward;          // env reward per row
  std::span<const std::uint8_t> acted;    // 1 = the row's agent acted this step
  std::span<const int> offsets, rows;     // the step's neighbourhoods (StepBatch CSR)
};

struct AlgorithmSpec {
  std::string_view name;                  // the --algo value
  std::string_view summary;               // one line: rewards, critic, advantage
  bool uses_neighbourhoods = false;       // the trainer checks the radius against the env's
  // CoPO's local coordination factor: drawn per agent-episode from the learner's LCF
  // distribution, seen by the policy as one extra input (lcf + 1) / 2; the learner keeps the LCF
  // parameters, their optimiser and a copy of the collecting policy.
  bool uses_lcf = false;
  int heads = 1;                          // value heads (value nets), each with its own reward
  // Per-head discounts.
  std::vector<double> (*gammas)(const PpoDef& ppo, const LcfDef& lcf) = nullptr;
  // Per-head rewards of every row, out [rows * heads] head-minor; rows that did not act are
  // never read. scratch is the caller's, reused between steps.
  void (*rewards)(const StepView& step, std::span<float> out, std::vector<float>& scratch) = nullptr;
  // Critic input size from the environment obs size and the policy input size.
  int (*critic_dim)(int obs_dim, int policy_dim) = nullptr;
  // The critic input of every row, out [rows * critic_dim], from the normalised env obs
  // [rows * obs_dim] and the actions executed this step [rows * 2]; nullptr = the policy obs.
  void (*critic_input)(std::span<const float> obs, int obs_dim, std::span<const float> executed,
                       const StepView& step, std::span<float> out) = nullptr;
  // One update on a finished rollout (progress in [0, 1] = fraction of the run done).
  UpdateStats (*update)(LearnerCore& core, const Rollout& rollout, int iteration, double progress) = nullptr;
};

// A registered algorithm (a handle to its description). Default: ippo.
class Algorithm {
 public:
  Algorithm();
  explicit Algorithm(const AlgorithmSpec& spec) : spec_(&spec) {}
  const AlgorithmSpec& spec() const { return *spec_; }
  const AlgorithmSpec* operator->() const { return spec_; }
  std::string_view name() const { return spec_->name; }
  bool operator==(const Algorithm& other) const { return spec_ == other.spec_; }

 private:
  const AlgorithmSpec* spec_;
};

// Every registered algorithm, in registry order (ippo first).
std::span<const Algorithm> algorithms();
std::string algorithm_names(std::string_view separator = ", ");  // "ippo, ippo-local, mfpo, copo"
std::string_view to_string(Algorithm algorithm);
Algorithm parse_algorithm(std::string_view name);  // InputError naming the known ones

// Shared pieces the descriptions are made of.
std::vector<double> own_gamma(const PpoDef& ppo, const LcfDef& lcf);  // {ppo.gamma}
int policy_sized_critic(int obs_dim, int policy_dim);                  // policy_dim
// The PPO update shared by the single-critic algorithms (learner.cpp): clipped surrogate on
// head 0's advantage, normalised per minibatch (PpoDef::normalize_advantages), plus the clipped
// value loss, for PpoDef::epochs passes over shuffled minibatches.
UpdateStats ppo_update(LearnerCore& core, const Rollout& rollout, int iteration, double progress);

}  // namespace starling::learn
