// learn: what makes one victim algorithm, as one description (AlgorithmSpec) per algorithm, each in
// a file of its own (ippo.cpp, ippo_local.cpp, mfpo.cpp, copo.cpp), listed in one registry
// (algorithm_registry.cpp). The trainer and the learner hold no `algorithm == X` branch: they ask
// the description for the policy's extra input, the critic input, the value heads (their rewards
// and gammas), the update and any state of the algorithm's own (learner side: AlgorithmState;
// trainer side: EpisodeInput), all defined in the algorithm's file. Adding an algorithm = one new
// file defining `const AlgorithmSpec& NAME_algorithm()` plus one line in the registry. No
// LibTorch here: an algorithm file that needs it includes learn/learner_core.hpp.
#pragma once

#include "learn/settings.hpp"

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace starling::learn {

class Learner;
class Rollout;
struct LearnerCore;     // the learner's networks and optimisers (learn/learner_core.hpp, LibTorch)
class AlgorithmState;   // an algorithm's own learner state (learn/learner_core.hpp, LibTorch)

// An algorithm's extra policy input, drawn once per agent-episode (CoPO's local coordination
// factor, copo.cpp). The trainer keeps one per run: it draws a value for every spawned agent,
// gives the policy feature(value) as one extra input and stores the value with each of the
// agent's transitions (Rollout::lcf).
class EpisodeInput {
 public:
  virtual ~EpisodeInput() = default;
  // A new agent-episode's value from the acting learner's distribution (Learner::lcf);
  // deterministic: the distribution's mean.
  virtual float draw(const Learner& learner, bool deterministic) = 0;
  virtual float feature(float value) const = 0;  // what the policy sees of it
  // The draws' random state, one line of the trainer's checkpoint text.
  virtual void write(std::ostream& out) const = 0;
  virtual void read(std::istream& in) = 0;
};

// One env step as the reward and critic functions see it, over every batch row.
struct StepView {
  std::span<const float> reward;          // env reward per row
  std::span<const std::uint8_t> acted;    // 1 = the row's agent acted this step
  std::span<const int> offsets, rows;     // the step's neighbourhoods (StepBatch CSR)
  // Rows whose reward may enter another row's mixed reward (empty: every row that acted); the
  // trainer's --defence drop-flagged leaves flagged cars out (learn/ppo_math.hpp).
  std::span<const std::uint8_t> mix = {};
};

struct AlgorithmSpec {
  std::string_view name;                  // the --algo value
  std::string_view summary;               // one line: rewards, critic, advantage
  bool uses_neighbourhoods = false;       // the trainer checks the radius against the env's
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
  // The algorithm's own learner state, made once the learner's networks and optimiser exist
  // (drawing from its generator after them); nullptr = none.
  std::unique_ptr<AlgorithmState> (*make_state)(LearnerCore& core) = nullptr;
  // The per-agent-episode policy input, seeded by the run's seed; nullptr = none (the policy
  // sees the environment's observation only).
  std::unique_ptr<EpisodeInput> (*episode_input)(std::uint64_t seed) = nullptr;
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
// The PPO update shared by the single-critic algorithms (ppo_update.cpp): clipped surrogate on
// head 0's advantage, normalised per minibatch (PpoDef::normalize_advantages), plus the clipped
// value loss, for PpoDef::epochs passes over shuffled minibatches.
UpdateStats ppo_update(LearnerCore& core, const Rollout& rollout, int iteration, double progress);

}  // namespace starling::learn
