// learn: the shared policy, its value network(s) and their PPO update, for the four victim
// algorithms (SPEC 5). Plain C++ facade (pimpl): LibTorch stays inside learner.cpp / nets.cpp.
//   ippo        own reward; one value net on the policy obs
//   ippo-local  reward = mean of own and neighbours' rewards (the trainer builds it); as ippo
//   mfpo        one central value net on [own obs, mean neighbour obs, mean neighbour action]
//   copo        policy obs = obs + (lcf + 1) / 2; three value nets (own, neighbourhood, global);
//               advantage cos(phi) A_own + sin(phi) A_nb; LCF distribution meta-gradient step
// docs/learning.md documents every setting, its default and where it differs from CoPO / RLlib.
#pragma once

#include "learn/ppo_math.hpp"
#include "learn/rollout.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace starling::learn {

enum class Algorithm { Ippo, IppoLocal, Mfpo, Copo };
std::string_view to_string(Algorithm algorithm);  // "ippo", "ippo-local", "mfpo", "copo"
Algorithm parse_algorithm(std::string_view name);  // InputError on an unknown name

// PPO hyperparameters (SPEC 5 and the "PPO implementation details"). Defaults are Starling's.
struct PpoDef {
  double gamma = 0.99;          // discount of the own / neighbourhood / local-mean reward
  double lambda = 0.95;         // GAE lambda (all heads)
  double lr = 3e-4;             // Adam learning rate of policy and value nets
  bool lr_anneal = false;       // linear decay of lr to 0 over the run (progress 0 -> 1)
  double adam_eps = 1e-5;       // Adam epsilon
  double clip = 0.2;            // surrogate ratio clip (RLlib TF default 0.3)
  double vf_clip = 10.0;        // value clip around the old prediction; <= 0 = unclipped
  double vf_coef = 1.0;         // weight of each value loss (value nets are separate)
  double entropy_coef = 0.0;    // entropy bonus
  double max_grad_norm = 0.5;   // joint L2 norm clip, applied to the policy's gradients and to
                                // the value nets' gradients separately; <= 0 = off
  int epochs = 5;               // passes over the rollout per update
  int minibatch = 512;          // samples per minibatch (agent transitions)
  int hidden = 256;             // width of both hidden layers of every MLP
  double init_log_std = 0.0;    // initial state-independent log-std (std 1)
  bool normalize_obs = false;   // running mean/var observation normaliser (off: RLlib's default
                                // NoFilter, as CoPO trains; every observation is already in [0, 1])
  double obs_clip = 10.0;       // clip of normalised observations
  void validate() const;        // InputError
};

// CoPO's local coordination factor and its meta-gradient (CoPO facts 2.6).
struct LcfDef {
  double init_mean = 0.0;       // initial LCF mean in (-1, 1) (param = atanh(mean)); 0 = 0 degrees
  double init_std = 0.1;        // initial LCF std (log-std parameter = log 0.1)
  double lr = 1e-4;             // Adam lr of the two LCF parameters
  int iters = 5;                // meta-gradient passes over the rollout per update
  int minibatch = 0;            // meta-gradient minibatch; 0 = PpoDef::minibatch
  double gamma_global = 1.0;    // discount of the global-reward head
  void validate() const;        // InputError
};

struct LearnerDef {
  Algorithm algorithm = Algorithm::Ippo;
  int obs_dim = 91;             // the environment's observation size (without the CoPO LCF)
  PpoDef ppo;
  LcfDef lcf;
  std::uint64_t seed = 0;       // network init, action sampling, minibatch shuffles, LCF samples
  int torch_threads = 1;        // torch::set_num_threads; 0 = leave LibTorch's default
  void validate() const;        // InputError
};

// What one update did (means over its minibatches unless said otherwise).
struct UpdateStats {
  double policy_loss = 0, value_loss = 0, entropy = 0;  // value_loss: sum over heads
  double approx_kl = 0, clip_fraction = 0;
  double explained_variance = 0;  // own (copo) / central (mfpo) head, before the update
  double policy_grad_norm = 0, value_grad_norm = 0;   // before clipping
  int minibatches = 0;            // PPO gradient steps taken
  std::size_t samples = 0;
  double lcf_mean = 0, lcf_std = 0;  // after the meta step (copo); 0 otherwise
  double lcf_grad_value = 0;      // mean <grad J_global(new), grad log pi_old> of the meta step
};

struct LcfDist {
  double mean = 0, std = 0;
};

class Learner {
 public:
  explicit Learner(const LearnerDef& def);
  ~Learner();
  Learner(const Learner&) = delete;
  Learner& operator=(const Learner&) = delete;

  const LearnerDef& def() const;
  int obs_dim() const;     // environment observation
  int policy_dim() const;  // obs_dim (+1 for copo)
  int critic_dim() const;  // policy_dim, or 2 * obs_dim + 2 for mfpo
  int heads() const;       // 1, or 3 for copo (own, neighbourhood, global)
  std::vector<double> gammas() const;  // per head

  // Observation normaliser over the environment obs (identity when ppo.normalize_obs is off).
  void update_normaliser(std::span<const float> raw, int rows, std::span<const std::uint8_t> mask);
  void normalise(std::span<const float> raw, int rows, std::span<float> out) const;
  const RunningNorm& normaliser() const;

  // Inference under NoGradGuard over a whole batch: obs [rows * policy_dim].
  // Samples a ~ N(mean, std) (unclipped; deterministic = the mean) and its log-prob.
  void act(std::span<const float> obs, int rows, std::span<float> actions, std::span<float> logp,
           bool deterministic = false);
  void log_prob(std::span<const float> obs, std::span<const float> actions, int rows,
                std::span<float> logp) const;
  void policy_mean(std::span<const float> obs, int rows, std::span<float> mean) const;
  std::array<float, 2> log_std() const;
  // critic_obs [rows * critic_dim] -> out [rows * heads], head-minor.
  void values(std::span<const float> critic_obs, int rows, std::span<float> out) const;

  // CoPO's LCF distribution (mean = tanh(param0), std = exp(clamp(param1, -20, 2))).
  LcfDist lcf() const;
  std::array<double, 2> lcf_parameters() const;

  // One PPO update (and for copo the LCF meta step) on a finished rollout. progress in [0, 1] is
  // the fraction of the run done (lr annealing). Throws SimulationError naming `iteration` on a
  // non-finite loss or gradient, before any parameter is changed by that minibatch.
  UpdateStats update(const Rollout& rollout, int iteration, double progress);

  // Checkpoints: everything the learner owns (networks, optimisers, normaliser, LCF, RNG state)
  // plus `extra`, an opaque string of the caller's state. Written to path + ".tmp", then renamed,
  // as the torch archive plus an integrity trailer (checkpoint_file.hpp). load() verifies the
  // trailer and every zip record's CRC-32 first, rejects a file of another algorithm or
  // observation size, or a corrupt one, with InputError naming the file, and returns extra.
  void save(const std::string& path, const std::string& extra) const;
  std::string load(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace starling::learn
