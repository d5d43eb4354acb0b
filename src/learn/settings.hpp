// learn: the settings of the victim algorithms (PpoDef, LcfDef) and what one update reports, as
// plain structs the CLI, the trainer and every algorithm file share. No LibTorch here.
// docs/learning.md section 6 documents every setting, its default, range and flag.
#pragma once

#include <cstddef>

namespace starling::learn {

// PPO hyperparameters (SPEC 5 and the "PPO implementation details"). Defaults are Starling's.
struct PpoDef {
  double gamma = 0.99;          // discount of the own / neighbourhood / local-mean reward
  double lambda = 0.95;         // GAE lambda (all heads)
  double lr = 3e-4;             // Adam learning rate of policy and value nets
  bool lr_anneal = true;        // linear decay of lr to 0 over the run (progress 0 -> 1); on since the
                                // 1M runs of issue 17 (docs/learning.md, "Learning that holds to 1M")
  double adam_eps = 1e-5;       // Adam epsilon
  double clip = 0.2;            // surrogate ratio clip (RLlib TF default 0.3)
  double dual_clip = 3.0;       // dual clip (Ye et al. 2020): a negative-advantage sample's term is
                                // at least dual_clip x A, so a ratio past it moves nothing; 0 = off,
                                // else > 1 + clip (docs/learning.md, "Samples the policy did not choose")
  double max_behaviour_weight = 2.0;  // --overlap: cap of the decoupled weight pi_prox / pi_behaviour
                                      // (a truncated importance weight, as V-trace's); >= 1
  double kl_coeff = 0.2;        // initial weight of RLlib's adaptive KL penalty kl_coeff x KL(pi_ref || pi);
                                // 0 = off (docs/learning.md, "The KL penalty")
  double kl_target = 0.01;      // its target: after each update the weight x1.5 when the update's mean
                                // KL > 2 x target, x0.5 when < target / 2 (RLlib's update_kl)
  double vf_clip = 10.0;        // value clip around the old prediction; <= 0 = unclipped
  double vf_coef = 1.0;         // weight of each value loss (value nets are separate)
  double entropy_coef = 0.0;    // entropy bonus
  double max_grad_norm = 0.5;   // joint L2 norm clip, applied to the policy's gradients and to
                                // the value nets' gradients separately; <= 0 = off
  int epochs = 5;               // passes over the rollout per update
  int minibatch = 512;          // samples per minibatch (agent transitions)
  int hidden = 256;             // width of the hidden layers of every MLP
  int layers = 2;               // hidden layers of every MLP (policy and value nets)
  double init_log_std = 0.0;    // initial state-independent log-std (std 1)
  bool normalize_obs = false;   // running mean/var observation normaliser (off: RLlib's default
                                // NoFilter, as CoPO trains; every observation is already in [0, 1])
  double obs_clip = 10.0;       // clip of normalised observations
  bool normalize_advantages = true;  // per-minibatch advantage normalisation (off: raw advantages)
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


// What one update did (means over its minibatches unless said otherwise).
struct UpdateStats {
  double policy_loss = 0, value_loss = 0, entropy = 0;  // value_loss: sum over heads
  double approx_kl = 0, clip_fraction = 0;
  double dual_clip_fraction = 0;  // share of samples whose term the dual clip held (PpoDef::dual_clip)
  double kl = 0;                  // mean analytic KL(pi_ref || pi) over the minibatches (with kl_coeff > 0)
  double kl_coeff = 0;            // the KL penalty's weight during this update (before its adaptation)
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

}  // namespace starling::learn
