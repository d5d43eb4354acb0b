// learn: the settings of the victim algorithms (PpoDef, LcfDef) and what one update reports, as
// plain structs the CLI, the trainer and every algorithm file share. No LibTorch here.
// Each setting is one row of its Def's table (core/setting.hpp); docs/learning.md section 6 explains them.
#pragma once

#include "core/setting.hpp"

#include <cstddef>

namespace starling::learn {

// PPO hyperparameters (SPEC 5 and the "PPO implementation details"). Defaults are Starling's. One
// row per setting (core/setting.hpp): field, type, default, key (--flag and INI key), Python
// keyword (none: Python does not train), unit, range, help. docs/learning.md section 6 explains them.
#define STARLING_PPO_SETTINGS(X)                                                                                       \
  X(gamma, double, 0.99, "gamma", "", "", open_closed(0, 1), "discount of the own / local / neighbourhood reward")     \
  X(lambda, double, 0.95, "gae-lambda", "", "", closed(0, 1), "GAE lambda of every value head")                     \
  X(lr, double, 3e-4, "lr", "", "", open_closed(0, 1), "Adam learning rate of policy and value nets")                \
  X(lr_anneal, bool, true, "lr-anneal", "", "", any(),                                                              \
    "true: decay the learning rate linearly to 0 over the run (CleanRL's default; kept learning from falling after "  \
    "its peak at 1M env steps, docs/learning.md); false: constant, as RLlib and CoPO")                                \
  X(adam_eps, double, 1e-5, "adam-eps", "", "", open_closed(0, 1), "Adam epsilon")                                    \
  X(clip, double, 0.2, "clip", "", "", open_closed(0, 10), "PPO surrogate ratio clip (RLlib's TF default, which CoPO used: 0.3)") \
  X(dual_clip, double, 3.0, "dual-clip", "", "", above(1).or_off(0),                                                  \
    "dual clip (Ye et al. 2020): a negative-advantage sample's surrogate term is held at >= dual-clip x A, so a "      \
    "ratio past it moves nothing; must be above 1 + --clip (docs/learning.md, \"Samples the policy did not choose\")")  \
  X(max_behaviour_weight, double, 2.0, "max-behaviour-weight", "", "", at_least(1),                                  \
    "with --overlap: cap of each sample's decoupled weight pi_prox / pi_behaviour (a truncated importance weight)")    \
  X(kl_coeff, double, 0.2, "kl-coeff", "", "", at_least(0),                                                           \
    "initial weight of RLlib's adaptive KL penalty on KL(pi at the update's start || pi); 0 = off")                   \
  X(kl_target, double, 0.01, "kl-target", "", "", above(0),                                                           \
    "the penalty's target KL: after each update its weight x1.5 above 2 x target, x0.5 below target / 2 (RLlib's update_kl)") \
  X(vf_clip, double, 10.0, "vf-clip", "", "", finite(), "value clip around the old prediction; <= 0 = unclipped")     \
  X(vf_coef, double, 1.0, "vf-coef", "", "", at_least(0), "weight of each value head's loss (value nets are separate)") \
  X(entropy_coef, double, 0.0, "entropy-coef", "", "", at_least(0), "entropy bonus weight")                          \
  X(max_grad_norm, double, 0.5, "max-grad-norm", "", "", at_least(0),                                                 \
    "joint L2 gradient-norm clip, the policy's and the value nets' gradients separately; 0 = off (RLlib's default)")   \
  X(epochs, int, 5, "epochs", "", "", closed(1, 1000), "passes over each rollout per update")                        \
  X(minibatch, int, 512, "minibatch", "", "agent transitions", at_least(2), "samples per minibatch")                  \
  X(hidden, int, 256, "hidden", "", "", closed(1, 4096), "width of every hidden layer of the policy and value nets")  \
  X(layers, int, 2, "layers", "", "", closed(1, 16), "hidden layers of the policy and value nets")                    \
  X(init_log_std, double, 0.0, "init-log-std", "", "", closed(-10, 2), "initial state-independent log-std of the policy (0 = std 1)") \
  X(normalize_obs, bool, false, "obs-norm", "", "", any(),                                                            \
    "running mean/variance observation normaliser (false: RLlib's default NoFilter, as CoPO trains; every "            \
    "observation is already in [0, 1])")                                                                             \
  X(obs_clip, double, 10.0, "obs-clip", "", "", open_closed(0, 1e6), "clip of normalised observations (with --obs-norm)") \
  X(normalize_advantages, bool, true, "adv-norm", "", "", any(), "normalise advantages per minibatch")

struct PpoDef {
  STARLING_SETTINGS(STARLING_PPO_SETTINGS)
  // The rows' ranges, then what one row cannot say (dual-clip above 1 + clip). InputError naming
  // each setting as `name` spells it.
  void validate(SettingNamer name = setting_key) const;
};

// CoPO's local coordination factor and its meta-gradient (CoPO facts 2.6); copo only.
#define STARLING_LCF_SETTINGS(X)                                                                                      \
  X(init_mean, double, 0.0, "lcf-init-mean", "", "", open(-1, 1), "copo: initial LCF mean (param = atanh(mean); 0 = 0 degrees)") \
  X(init_std, double, 0.1, "lcf-init-std", "", "", open_closed(0, 7.38905609893065), "copo: initial LCF std (at most exp(2), the std's clamp)") \
  X(lr, double, 1e-4, "lcf-lr", "", "", open_closed(0, 1), "copo: Adam learning rate of the two LCF parameters")     \
  X(iters, int, 5, "lcf-iters", "", "", closed(0, 1000), "copo: LCF meta-gradient passes over each rollout (0 = the LCF stays fixed)") \
  X(minibatch, int, 0, "lcf-minibatch", "", "agent transitions", at_least(2).or_off(0, "= --minibatch"),             \
    "copo: meta-gradient minibatch")                                                                                 \
  X(gamma_global, double, 1.0, "lcf-gamma-global", "", "", open_closed(0, 1), "copo: discount of the global-reward head")

struct LcfDef {
  STARLING_SETTINGS(STARLING_LCF_SETTINGS)
  void validate(SettingNamer name = setting_key) const;  // InputError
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
