// The PPO update and the CoPO LCF meta-gradient on small constructed problems.
#include "core/errors.hpp"
#include "learn/learner.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace starling::learn {
namespace {

// A one-state bandit: every transition is a one-step agent-episode that terminates, so its
// advantage is r - V. Reward peaks at the action (0.5, -0.3).
double bandit_reward(float a0, float a1) { return -(a0 - 0.5) * (a0 - 0.5) - (a1 + 0.3) * (a1 + 0.3); }

void collect_bandit(Learner& learner, Rollout& ro, int n) {
  const int pd = learner.policy_dim();
  std::vector<float> obs(static_cast<std::size_t>(n * pd), 0.5f), a(static_cast<std::size_t>(n * 2)),
      lp(static_cast<std::size_t>(n)), v(static_cast<std::size_t>(n));
  learner.act(obs, n, a, lp);
  learner.values(obs, n, v);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const float r = static_cast<float>(bandit_reward(a[2 * k], a[2 * k + 1]));
    ro.add(i, i, {obs.data() + k * static_cast<std::size_t>(pd), static_cast<std::size_t>(pd)},
           {obs.data() + k * static_cast<std::size_t>(pd), static_cast<std::size_t>(pd)}, {a[2 * k], a[2 * k + 1]},
           lp[k], {&v[k], 1}, {&r, 1});
    ro.end(i, /*terminated=*/true, {});
  }
  const std::vector<double> g = learner.gammas();
  ro.finish(g, learner.def().ppo.lambda);
}

// Learner::complete on a copo rollout (3 heads) of more rows than one evaluation batch (4096):
// every pending value and bootstrap equals Learner::values of its own critic input alone, and the
// advantages are those of Rollout::finish on the given values (GAE by hand: r + gamma V' - V for
// one-step trajectories with a bootstrap).
TEST(Update, CompleteEvaluatesPendingValuesInBatchesAsOneByOne) {
  LearnerDef def;
  def.algorithm = parse_algorithm("copo");
  def.obs_dim = 3;
  def.ppo.hidden = 16;
  def.seed = 4;
  Learner learner(def);
  const int pd = learner.policy_dim(), cd = learner.critic_dim(), heads = learner.heads();
  ASSERT_EQ(heads, 3);
  const int n = 5000;
  Rollout ro(pd, cd, heads);
  std::vector<float> obs(static_cast<std::size_t>(pd)), next(static_cast<std::size_t>(cd));
  const std::vector<float> r{1.0f, 0.5f, -0.25f};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < pd; ++j) obs[static_cast<std::size_t>(j)] = std::sin(0.01f * static_cast<float>(i * (j + 1)));
    for (int j = 0; j < cd; ++j) next[static_cast<std::size_t>(j)] = std::cos(0.02f * static_cast<float>(i + j));
    ro.add(i, i, obs, obs, {0.0f, 0.0f}, 0.0f, {}, r);
    if (i % 2 == 0) {
      ro.end(i, /*terminated=*/true, {});
    } else {
      ro.end_pending(i, next);
    }
  }
  learner.complete(ro);
  ASSERT_FALSE(ro.values_pending());
  const std::vector<double> gammas = learner.gammas();
  std::vector<float> v(static_cast<std::size_t>(heads)), vb(static_cast<std::size_t>(heads));
  for (int i : {0, 1, 4095, 4096, 4097, n - 1}) {
    const auto k = static_cast<std::size_t>(i);
    learner.values(ro.critic_obs().subspan(k * static_cast<std::size_t>(cd), static_cast<std::size_t>(cd)), 1, v);
    for (int j = 0; j < cd; ++j) next[static_cast<std::size_t>(j)] = std::cos(0.02f * static_cast<float>(i + j));
    learner.values(next, 1, vb);
    for (int h = 0; h < heads; ++h) {
      const auto hh = static_cast<std::size_t>(h);
      EXPECT_NEAR(ro.values(h)[k], v[hh], 1e-5) << i << " head " << h;
      const double boot = i % 2 == 0 ? 0.0 : gammas[hh] * vb[hh];
      EXPECT_NEAR(ro.advantages(h)[k], r[hh] + boot - v[hh], 1e-4) << i << " head " << h;
    }
  }
}

TEST(Update, PpoMovesTheBanditPolicyTowardsTheBestAction) {
  LearnerDef def;
  def.obs_dim = 2;
  def.ppo.hidden = 32;
  def.ppo.lr = 3e-3;
  def.seed = 5;
  Learner learner(def);
  const std::vector<float> obs{0.5f, 0.5f};
  std::vector<float> mean(2);
  learner.policy_mean(obs, 1, mean);
  const double before = std::hypot(mean[0] - 0.5, mean[1] + 0.3);
  UpdateStats stats;
  for (int it = 0; it < 15; ++it) {
    Rollout ro(learner.policy_dim(), learner.critic_dim(), learner.heads());
    collect_bandit(learner, ro, 1024);
    stats = learner.update(ro, it, 0.0);
  }
  learner.policy_mean(obs, 1, mean);
  const double after = std::hypot(mean[0] - 0.5, mean[1] + 0.3);
  EXPECT_LT(after, 0.5 * before) << "mean " << mean[0] << ", " << mean[1];
  EXPECT_EQ(stats.minibatches, 5 * 2);  // 5 epochs x round(1024 / 512)
  EXPECT_EQ(stats.samples, 1024u);
  EXPECT_TRUE(std::isfinite(stats.policy_loss));
  EXPECT_GT(stats.value_loss, 0.0);
  EXPECT_GE(stats.approx_kl, 0.0);
  EXPECT_GE(stats.clip_fraction, 0.0);
  EXPECT_LE(stats.clip_fraction, 1.0);
  EXPECT_GT(stats.explained_variance, -10.0);
  EXPECT_LE(stats.policy_grad_norm, 1e6);
  // entropy of 2 dims with log-std s: 2 * (s + 1.4189)
  const auto ls = learner.log_std();
  EXPECT_NEAR(stats.entropy, ls[0] + ls[1] + 2 * 1.418938533, 0.05);
}

// Decoupled PPO (LearnerDef::decoupled, on with --overlap). On data its own policy collected it is
// plain PPO (the proximal policy is the behaviour policy, every weight 1). On data a policy two
// updates older collected (the overlap's lag), its clip is centred on the learner's own policy:
// the first epoch starts at ratio 1, so fewer samples are clipped than by plain PPO, which
// measures its ratios from the old behaviour policy.
TEST(Update, DecoupledIsPlainPpoWithoutLagAndClipsLessWithIt) {
  LearnerDef def;
  def.obs_dim = 2;
  def.ppo.hidden = 32;
  def.ppo.lr = 3e-3;
  def.seed = 8;
  LearnerDef dec = def;
  dec.decoupled = true;
  Learner plain(def), decoupled(dec), behaviour(def);
  const std::vector<float> obs{0.5f, 0.5f};
  std::vector<float> mp(2), md(2);
  {
    Rollout ro(plain.policy_dim(), plain.critic_dim(), plain.heads());
    collect_bandit(behaviour, ro, 1024);  // the same weights as both learners (same seed)
    const UpdateStats sp = plain.update(ro, 0, 0.0);
    const UpdateStats sd = decoupled.update(ro, 0, 0.0);
    plain.policy_mean(obs, 1, mp);
    decoupled.policy_mean(obs, 1, md);
    EXPECT_NEAR(mp[0], md[0], 1e-4);
    EXPECT_NEAR(mp[1], md[1], 1e-4);
    EXPECT_NEAR(sp.clip_fraction, sd.clip_fraction, 0.02);
  }
  // A second update on data of the never-updated policy: a lag of one update.
  double clipped_plain = 0, clipped_decoupled = 0;
  for (int round = 0; round < 3; ++round) {
    Rollout ro(plain.policy_dim(), plain.critic_dim(), plain.heads());
    collect_bandit(behaviour, ro, 1024);
    clipped_plain += plain.update(ro, 1 + round, 0.0).clip_fraction;
    clipped_decoupled += decoupled.update(ro, 1 + round, 0.0).clip_fraction;
  }
  EXPECT_LT(clipped_decoupled, clipped_plain);
  decoupled.policy_mean(obs, 1, md);
  EXPECT_TRUE(std::isfinite(md[0]) && std::isfinite(md[1]));
}

TEST(Update, NonFiniteLossIsASimulationErrorNamingTheIteration) {
  LearnerDef def;
  def.obs_dim = 2;
  def.ppo.hidden = 8;
  Learner learner(def);
  Rollout ro(learner.policy_dim(), learner.critic_dim(), learner.heads());
  const std::vector<float> obs{0.1f, 0.2f};
  const float v = 0.0f, r = std::nanf("");
  for (int i = 0; i < 4; ++i) {
    ro.add(i, i, obs, obs, {0.0f, 0.0f}, -1.0f, {&v, 1}, {&r, 1});
    ro.end(i, true, {});
  }
  const std::vector<double> g = learner.gammas();
  ro.finish(g, 0.95);
  std::vector<float> before(2), after(2);
  learner.policy_mean(obs, 1, before);
  try {
    learner.update(ro, 7, 0.0);
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("iteration 7"), std::string::npos) << e.what();
  }
  learner.policy_mean(obs, 1, after);
  EXPECT_EQ(before, after);  // nothing was applied
}

// Samples the policy did not choose (issue 18, item 0): a bandit rollout in which every 20th
// transition holds an action 10 standard deviations from the behaviour policy's mean along
// steering, on the side the optimum (0.5, -0.3) pulls the mean towards, scored by the behaviour
// policy as the trainer scores a poisoned car's recorded action. Its reward is that of the mean
// action less 0.5: a mildly bad sample (negative advantage), as a poisoned car's own progress
// reward is. As the learner's mean moves right, such a sample grows more likely under it than
// under the policy that scored it, by about exp(10 x the shift / std): its ratio, and with
// --overlap's decoupled weight pi_prox / pi_behaviour, grow without limit unless bounded.
struct PoisonedRun {
  double max_loss = -1e300, min_loss = 1e300, max_dual_fraction = 0, mean_step = 0;
  bool finite = true;
};
PoisonedRun poisoned_bandit(double dual_clip, bool decoupled, double max_weight, int updates, double lr = 3e-3) {
  LearnerDef def;
  def.obs_dim = 2;
  def.ppo.hidden = 32;
  def.ppo.lr = lr;
  def.ppo.dual_clip = dual_clip;
  def.ppo.max_behaviour_weight = max_weight;
  def.ppo.max_grad_norm = 0.0;  // nothing else bounds the step
  def.ppo.kl_coeff = 0.0;
  def.decoupled = decoupled;
  def.seed = 21;
  Learner learner(def), behaviour(def);  // same seed: the same initial weights
  Learner& actor = decoupled ? behaviour : learner;  // decoupled: a behaviour policy that never learns
  const std::vector<float> obs{0.5f, 0.5f};
  std::vector<float> mean(2);
  learner.policy_mean(obs, 1, mean);
  const double first = std::hypot(mean[0] - 0.5, mean[1] + 0.3);
  PoisonedRun out;
  const int n = 1024, pd = learner.policy_dim();
  for (int it = 0; it < updates; ++it) {
    Rollout ro(pd, learner.critic_dim(), learner.heads());
    std::vector<float> o(static_cast<std::size_t>(n * pd), 0.5f), a(static_cast<std::size_t>(n * 2)),
        lp(static_cast<std::size_t>(n)), v(static_cast<std::size_t>(n)), m(2);
    actor.act(o, n, a, lp);
    actor.values(o, n, v);
    actor.policy_mean(obs, 1, m);
    const std::array<float, 2> ls = actor.log_std();
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      float r = static_cast<float>(bandit_reward(a[2 * k], a[2 * k + 1]));
      if (i % 20 == 0) {
        a[2 * k] = m[0] + 10.0f * std::exp(ls[0]);
        a[2 * k + 1] = m[1];
        actor.log_prob(obs, {a.data() + 2 * k, 2}, 1, {lp.data() + k, 1});
        r = static_cast<float>(bandit_reward(m[0], m[1]) - 0.5);
      }
      ro.add(i, i, {o.data() + k * static_cast<std::size_t>(pd), static_cast<std::size_t>(pd)},
             {o.data() + k * static_cast<std::size_t>(pd), static_cast<std::size_t>(pd)}, {a[2 * k], a[2 * k + 1]},
             lp[k], {&v[k], 1}, {&r, 1});
      ro.end(i, true, {});
    }
    const std::vector<double> g = learner.gammas();
    ro.finish(g, 0.95);
    try {
      const UpdateStats s = learner.update(ro, it, 0.0);
      out.max_loss = std::max(out.max_loss, s.policy_loss);
      out.min_loss = std::min(out.min_loss, s.policy_loss);
      out.max_dual_fraction = std::max(out.max_dual_fraction, s.dual_clip_fraction);
    } catch (const SimulationError&) {
      out.finite = false;  // a non-finite loss or gradient
      return out;
    }
  }
  learner.policy_mean(obs, 1, mean);
  out.mean_step = std::hypot(mean[0] - 0.5, mean[1] + 0.3) / first;
  return out;
}

// With the bounds every minibatch's loss lies within the formula's: advantages are normalised per
// minibatch (mean 0, std 1, so mean |A| <= 1), a term is at most (1 + clip) A for A > 0 and at
// least dual_clip x A for A < 0, so -(1 + clip) <= loss <= dual_clip; with --overlap's decoupled
// weights capped at max_behaviour_weight (2), both bounds scale by 2. The policy still learns the
// bandit. Without them the same rollouts drive the loss past the bound.
TEST(Update, DualClipBoundsFarOffPolicySamples) {
  // Plain PPO at lr 3e-2: within one update the mean moves far enough for the poisoned samples'
  // ratios to pass 3 (exp(10 x 0.11)).
  const PoisonedRun held = poisoned_bandit(3.0, false, 2.0, 12, 3e-2);
  ASSERT_TRUE(held.finite);
  EXPECT_LE(held.max_loss, 3.0 + 1e-4);
  EXPECT_GE(held.min_loss, -1.2 - 1e-4);
  EXPECT_GT(held.max_dual_fraction, 0.0);   // the dual clip held some poisoned terms
  EXPECT_LT(held.max_dual_fraction, 0.06);  // and only those (one sample in 20 is poisoned)
  EXPECT_LT(held.mean_step, 0.8);           // it learned despite them
  const PoisonedRun open = poisoned_bandit(0.0, false, 2.0, 12, 3e-2);
  EXPECT_TRUE(!open.finite || open.max_loss > 3.0) << open.max_loss;
}

TEST(Update, BehaviourWeightCapBoundsFarOffPolicySamplesUnderOverlap) {
  // A behaviour policy that never learns (a lag that grows each update) at lr 3e-3.
  const PoisonedRun capped = poisoned_bandit(3.0, true, 2.0, 12);
  ASSERT_TRUE(capped.finite);
  EXPECT_LE(capped.max_loss, 2.0 * 3.0 + 1e-4);
  EXPECT_GE(capped.min_loss, -2.0 * 1.2 - 1e-4);
  EXPECT_LT(capped.mean_step, 0.8);
  // Uncapped, the poisoned samples' weights reach exp(0.5 x (10^2 - (10 - shift)^2)): the loss
  // runs to about -1e17 and the policy leaves the optimum far behind.
  const PoisonedRun open = poisoned_bandit(0.0, true, 1e30, 12);
  EXPECT_TRUE(!open.finite || open.min_loss < -2.0 * 1.2 * 1e3) << open.min_loss;
  EXPECT_TRUE(!open.finite || open.mean_step > 1.0) << open.mean_step;
}

// RLlib's adaptive KL penalty (update_kl): the weight used by an update is reported, and after it
// the weight grows x1.5 when the update's mean KL exceeded 2 x kl_target and halves when it stayed
// below kl_target / 2. A large learning rate moves the bandit policy far (KL well above 0.02), a
// tiny one barely (KL far below 0.005).
TEST(Update, KlPenaltyWeightFollowsTheUpdatesKl) {
  for (const auto& [lr, factor] : {std::pair{3e-2, 1.5}, std::pair{1e-7, 0.5}}) {
    LearnerDef def;
    def.obs_dim = 2;
    def.ppo.hidden = 32;
    def.ppo.lr = lr;
    def.ppo.kl_coeff = 0.2;
    def.ppo.kl_target = 0.01;
    def.seed = 5;
    Learner learner(def);
    std::vector<double> coeffs;
    for (int it = 0; it < 3; ++it) {
      Rollout ro(learner.policy_dim(), learner.critic_dim(), learner.heads());
      collect_bandit(learner, ro, 1024);
      const UpdateStats s = learner.update(ro, it, 0.0);
      coeffs.push_back(s.kl_coeff);
      if (factor > 1) {
        EXPECT_GT(s.kl, 0.02) << it;
      } else {
        EXPECT_LT(s.kl, 0.005) << it;
      }
    }
    EXPECT_DOUBLE_EQ(coeffs[0], 0.2);
    EXPECT_NEAR(coeffs[1], 0.2 * factor, 1e-12);
    EXPECT_NEAR(coeffs[2], 0.2 * factor * factor, 1e-12);
  }
  // Off: the weight stays 0 and no KL is computed.
  LearnerDef off;
  off.obs_dim = 2;
  off.ppo.hidden = 8;
  off.ppo.kl_coeff = 0.0;
  Learner learner(off);
  Rollout ro(learner.policy_dim(), learner.critic_dim(), learner.heads());
  collect_bandit(learner, ro, 256);
  const UpdateStats s = learner.update(ro, 0, 0.0);
  EXPECT_EQ(s.kl_coeff, 0.0);
  EXPECT_EQ(s.kl, 0.0);
}

// CoPO global coordination on a constructed case. All samples share one state; their actions lie
// above the policy mean and the global advantage grows with the action, so the first-order effect
// of a PPO step on J_global is positive for any advantage that also grows with the action. The
// neighbourhood advantage is aligned with the global one and the own advantage opposed to it, so
// raising the LCF (more weight on neighbours) raises J_global: the meta step must raise the LCF
// mean. With the roles swapped it must lower it.
double lcf_mean_after_meta_step(double nb_sign) {
  LearnerDef def;
  def.algorithm = parse_algorithm("copo");
  def.obs_dim = 3;
  def.ppo.hidden = 16;
  def.ppo.lr = 1e-8;  // leave the policy (almost) where it was: isolate the meta step
  def.ppo.epochs = 1;
  def.lcf.lr = 1e-2;
  def.lcf.iters = 3;
  def.seed = 9;
  Learner learner(def);
  const int n = 64;
  Rollout ro(learner.policy_dim(), learner.critic_dim(), learner.heads());
  const std::vector<float> obs{0.2f, 0.4f, 0.6f, 0.5f};  // last entry: (lcf + 1) / 2 for lcf 0
  std::vector<float> mean(2);
  learner.policy_mean(obs, 1, mean);
  for (int i = 0; i < n; ++i) {
    const float dev = 1.5f + 0.03f * static_cast<float>(i);  // in units of std (= 1)
    const std::vector<float> a{mean[0] + dev, mean[1] + dev};
    float lp = 0.0f;
    learner.log_prob(obs, a, 1, {&lp, 1});
    const float g = static_cast<float>(i);
    const std::vector<float> values{0.0f, 0.0f, 0.0f};
    const std::vector<float> rewards{static_cast<float>(-nb_sign) * (g + 10.0f), static_cast<float>(nb_sign) * (g + 10.0f), g};
    ro.add(i, i, obs, obs, {a[0], a[1]}, lp, values, rewards, 0.0f);
    ro.end(i, true, {});
  }
  const std::vector<double> gm = learner.gammas();
  ro.finish(gm, 0.95);
  const UpdateStats s = learner.update(ro, 0, 0.0);
  EXPECT_GT(s.lcf_grad_value, 0.0);
  EXPECT_NEAR(s.lcf_mean, learner.lcf().mean, 1e-9);
  return learner.lcf().mean;
}

TEST(Update, LcfMetaGradientMovesTheMeanTowardsTheGlobalObjective) {
  EXPECT_GT(lcf_mean_after_meta_step(+1.0), 0.01);
  EXPECT_LT(lcf_mean_after_meta_step(-1.0), -0.01);
}

}  // namespace
}  // namespace starling::learn
