// PPO loss terms against hand-computed values, through learn/probe.hpp, which runs the update's
// hand-written losses (learn/loss_grad.hpp); and their gradients against LibTorch autograd.
#include "support/learn_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

namespace starling::learn {
namespace {

TEST(PpoLoss, ClippedSurrogateHandComputed) {
  // ratios 1, 1.5, 0.5, 1.1 with advantages 1, 1, -1, -2 and clip 0.2:
  //   min(1, 1) = 1;  min(1.5, 1.2) = 1.2;  min(-0.5, -0.8) = -0.8;  min(-2.2, -2.2) = -2.2
  //   loss = -mean = -(1 + 1.2 - 0.8 - 2.2) / 4 = 0.2
  const std::vector<float> logp_old{0.0f, 0.0f, 0.0f, 0.0f};
  const std::vector<float> logp_new{0.0f, std::log(1.5f), std::log(0.5f), std::log(1.1f)};
  const std::vector<float> adv{1.0f, 1.0f, -1.0f, -2.0f};
  const auto s = probe::clipped_surrogate(logp_new, logp_old, adv, 0.2);
  EXPECT_NEAR(s.loss, 0.2, 1e-6);
  EXPECT_NEAR(s.clip_fraction, 0.5, 1e-9);  // |r - 1| > 0.2 for r = 1.5 and 0.5
  // approx_kl = mean((r - 1) - log r) = (0 + 0.094535 + 0.193147 + 0.004690) / 4
  const double kl = ((0.5 - std::log(1.5)) + (-0.5 - std::log(0.5)) + (0.1 - std::log(1.1))) / 4.0;
  EXPECT_NEAR(s.approx_kl, kl, 1e-6);
  EXPECT_NEAR(kl, 0.0730930, 1e-6);
}

// Decoupled PPO: the same ratios (now against the proximal policy) with behaviour weights
// 2, 0.5, 1, 0.25: loss = -(2 * 1 + 0.5 * 1.2 + 1 * -0.8 + 0.25 * -2.2) / 4 = -0.3125; the
// diagnostics are the unweighted ones.
TEST(PpoLoss, DecoupledSurrogateWeightsEachSampleByItsBehaviourWeight) {
  const std::vector<float> logp_prox{0.0f, 0.0f, 0.0f, 0.0f};
  const std::vector<float> logp_new{0.0f, std::log(1.5f), std::log(0.5f), std::log(1.1f)};
  const std::vector<float> adv{1.0f, 1.0f, -1.0f, -2.0f};
  const std::vector<float> w{2.0f, 0.5f, 1.0f, 0.25f};
  const auto s = probe::clipped_surrogate(logp_new, logp_prox, adv, 0.2, w);
  EXPECT_NEAR(s.loss, -0.3125, 1e-6);
  EXPECT_NEAR(s.clip_fraction, 0.5, 1e-9);
  const std::vector<float> ones(4, 1.0f);
  EXPECT_NEAR(probe::clipped_surrogate(logp_new, logp_prox, adv, 0.2, ones).loss, 0.2, 1e-6);  // = plain PPO
}

// Dual clip 3 (Ye et al. 2020), clip 0.2: ratios 5, 2, 5, 0.5 with advantages -1, -1, 1, -2:
//   A < 0, r = 5: min(-5, -1.2) = -5, max(-5, -3) = -3 (held: no gradient)
//   A < 0, r = 2: min(-2, -1.2) = -2, max(-2, -3) = -2
//   A > 0, r = 5: min(5, 1.2) = 1.2 (the dual clip never touches a positive advantage)
//   A < 0, r = .5: min(-1, -1.6) = -1.6, max(-1.6, -3) = -1.6
//   loss = -(-3 - 2 + 1.2 - 1.6) / 4 = 1.35; without the dual clip -(-5 - 2 + 1.2 - 1.6) / 4 = 1.85
TEST(PpoLoss, DualClipHoldsNegativeAdvantageTermsAtDualClipTimesA) {
  const std::vector<float> logp_old(4, 0.0f);
  const std::vector<float> logp_new{std::log(5.0f), std::log(2.0f), std::log(5.0f), std::log(0.5f)};
  const std::vector<float> adv{-1.0f, -1.0f, 1.0f, -2.0f};
  const auto s = probe::clipped_surrogate(logp_new, logp_old, adv, 0.2, {}, 3.0);
  EXPECT_NEAR(s.loss, 1.35, 1e-6);
  EXPECT_NEAR(s.dual_clip_fraction, 0.25, 1e-12);
  EXPECT_NEAR(probe::clipped_surrogate(logp_new, logp_old, adv, 0.2).loss, 1.85, 1e-6);
}

TEST(PpoLoss, SurrogateAtRatioOneIsMinusTheMeanAdvantage) {
  const std::vector<float> lp{0.3f, -1.0f, 2.0f};
  const std::vector<float> adv{1.0f, 2.0f, 6.0f};
  const auto s = probe::clipped_surrogate(lp, lp, adv, 0.2);
  EXPECT_NEAR(s.loss, -3.0, 1e-6);
  EXPECT_EQ(s.clip_fraction, 0.0);
  EXPECT_NEAR(s.approx_kl, 0.0, 1e-9);
}

TEST(PpoLoss, ClippedValueLossHandComputed) {
  // v_old = 0, vf_clip = 2:
  //   v=1,   R=2:  (1-2)^2 = 1,   v_clip = 1:  1      -> 1
  //   v=5,   R=0:  25,            v_clip = 2:  4      -> 25
  //   v=-3,  R=-1: 4,             v_clip = -2: 1      -> 4
  //   v=3.5, R=3:  0.25,          v_clip = 2:  1      -> 1   (the clipped term wins)
  //   loss = 0.5 * (1 + 25 + 4 + 1) / 4 = 3.875
  const std::vector<float> v{1.0f, 5.0f, -3.0f, 3.5f};
  const std::vector<float> v_old{0.0f, 0.0f, 0.0f, 0.0f};
  const std::vector<float> ret{2.0f, 0.0f, -1.0f, 3.0f};
  EXPECT_NEAR(probe::clipped_value_loss(v, v_old, ret, 2.0), 3.875, 1e-6);
  // Unclipped: 0.5 * (1 + 25 + 4 + 0.25) / 4
  EXPECT_NEAR(probe::clipped_value_loss(v, v_old, ret, 0.0), 3.78125, 1e-6);
}

double mean_of(const std::vector<float>& x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}
double pop_std_of(const std::vector<float>& x) {
  const double m = mean_of(x);
  double s = 0.0;
  for (float v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size()));
}

TEST(PpoLoss, AdvantageNormalisation) {
  const std::vector<float> adv{1.0f, 2.0f, 3.0f, 4.0f};
  const auto z = probe::normalize_advantages(adv);
  const double sd = std::sqrt(1.25);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(z[k], (adv[k] - 2.5) / sd, 1e-5);
}

TEST(PpoLoss, EachMinibatchIsNormalisedToMeanZeroStdOne) {
  // 1300 skewed advantages in minibatches of 512 -> round(1300 / 512) = 3 minibatches of
  // 434, 433, 433 samples; every one has mean 0 and std 1 on its own.
  std::vector<float> adv(1300);
  for (std::size_t k = 0; k < adv.size(); ++k) adv[k] = static_cast<float>(k * k % 97) * 0.37f + 5.0f;
  const auto batches = probe::minibatch_advantages(adv, 512, 7);
  ASSERT_EQ(batches.size(), 3u);
  std::size_t total = 0;
  for (const auto& mb : batches) {
    EXPECT_GE(mb.size(), 433u);
    EXPECT_LE(mb.size(), 434u);
    EXPECT_NEAR(mean_of(mb), 0.0, 1e-5);
    EXPECT_NEAR(pop_std_of(mb), 1.0, 1e-4);
    total += mb.size();
  }
  EXPECT_EQ(total, adv.size());
}

}  // namespace
// The update's hand-written loss gradients (learn/loss_grad.hpp) against autograd through the
// tensor reference of the same losses, on seeded minibatches where both clips cut some rows.
void expect_gradients_match(const probe::LossGradComparison& r) {
  EXPECT_GT(r.clip_fraction, 0.1);  // both sides of the policy clip were exercised
  EXPECT_LT(r.clip_fraction, 0.9);
  EXPECT_LT(r.policy_loss_diff, 1e-5);
  EXPECT_LT(r.clip_fraction_diff, 1e-6);  // LibTorch means in float
  EXPECT_LT(r.approx_kl_diff, 1e-6);
  ASSERT_GT(r.mean_grad_scale, 1e-3);
  EXPECT_LT(r.mean_grad_diff, 1e-5 * r.mean_grad_scale);
  ASSERT_GT(r.log_std_grad_scale, 1e-3);
  EXPECT_LT(r.log_std_grad_diff, 1e-5 * r.log_std_grad_scale);
  EXPECT_LT(r.value_loss_diff, 1e-5);
  ASSERT_GT(r.value_grad_scale, 1e-4);
  EXPECT_LT(r.value_grad_diff, 1e-6 * r.value_grad_scale + 1e-9);
}

TEST(PpoLoss, HandGradientsEqualAutogradPlainPpo) {
  const probe::LossGradComparison r = probe::compare_loss_gradients(512, 0.2, 0.2, false, 11);
  EXPECT_GT(r.value_clip_fraction, 0.1);
  EXPECT_LT(r.value_clip_fraction, 0.9);
  expect_gradients_match(r);
}

TEST(PpoLoss, HandGradientsEqualAutogradDecoupledWeights) {
  expect_gradients_match(probe::compare_loss_gradients(333, 0.3, 0.5, true, 12));
}

TEST(PpoLoss, HandGradientsEqualAutogradWithoutValueClip) {
  const probe::LossGradComparison r = probe::compare_loss_gradients(64, 0.1, 0.0, false, 13);
  EXPECT_EQ(r.value_clip_fraction, 0.0);
  expect_gradients_match(r);
}

TEST(PpoLoss, HandGradientsEqualAutogradWithTheDualClip) {
  // Ratios 0.3 nats around 1: dual clip 1.3 (> 1 + 0.2) holds some negative-advantage rows.
  const probe::LossGradComparison r = probe::compare_loss_gradients(512, 0.2, 0.2, false, 14, 1.3);
  EXPECT_GT(r.dual_clip_fraction, 0.03);
  EXPECT_LT(r.dual_clip_fraction, 0.5);
  expect_gradients_match(r);
  expect_gradients_match(probe::compare_loss_gradients(333, 0.2, 0.5, true, 15, 1.3));
}

// CoPO's LCF step by hand against autograd: inside both clamps, and with log std beyond the upper
// clamp (2), where no gradient reaches p1.
TEST(PpoLoss, LcfGradientEqualsAutograd) {
  for (const auto& [p0, p1] : {std::pair{0.3, -0.5}, std::pair{-1.2, 0.4}, std::pair{0.8, 2.5}}) {
    const probe::LcfGradComparison r = probe::compare_lcf_gradient(257, p0, p1, 5);
    EXPECT_NEAR(r.loss_hand, r.loss_autograd, 1e-5) << p0 << ", " << p1;
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(r.grad_hand[k], r.grad_autograd[k], 1e-5 * (1.0 + std::abs(r.grad_autograd[k]))) << p0 << ", " << p1 << " k " << k;
    }
    ASSERT_GT(std::abs(r.grad_autograd[0]), 1e-4);
    if (p1 > 2.0) {
      EXPECT_EQ(r.grad_hand[1], 0.0);
    } else {
      ASSERT_GT(std::abs(r.grad_autograd[1]), 1e-4);
    }
  }
}

}  // namespace starling::learn

#include "learn/loss_grad.hpp"

namespace starling::learn {
namespace {

// RLlib's KL penalty term: KL(N(mu_ref, s_ref) || N(mu, s)) per dimension is
// log(s / s_ref) + (s_ref^2 + (mu_ref - mu)^2) / (2 s^2) - 1/2; with s_ref = 1, s = e^0.5 and a
// mean shift of 1 that is 0.5 + 2 / (2e) - 0.5 = 1/e per dimension. The gradients against central
// finite differences of the same function.
TEST(PpoLoss, GaussianKlAndItsGradient) {
  const std::vector<float> mean_ref{0.0f, 0.0f}, mean{1.0f, -1.0f}, ls_ref{0.0f, 0.0f}, ls{0.5f, 0.5f};
  std::vector<float> d_mean(2, 0.0f);
  double d_ls[2] = {};
  EXPECT_NEAR(gaussian_kl_grad(mean_ref, ls_ref, mean, ls, 1.0, d_mean, d_ls), 2.0 / std::exp(1.0), 1e-6);
  // Three rows, random-ish values; the KL is the rows' mean.
  const std::vector<float> mr{0.3f, -0.2f, 1.1f, 0.4f, -0.7f, 0.0f}, m{0.5f, -0.1f, 0.9f, 0.8f, -0.6f, -0.3f};
  const std::vector<float> lr{-0.4f, 0.1f}, l{-0.5f, 0.3f};
  std::vector<float> g(6, 0.0f), scratch(6, 0.0f);
  double gl[2] = {}, sl[2] = {};
  const double coef = 0.7;
  gaussian_kl_grad(mr, lr, m, l, coef, g, gl);
  const auto kl_at = [&](std::vector<float> mm, std::vector<float> ll) {
    std::fill(scratch.begin(), scratch.end(), 0.0f);
    sl[0] = sl[1] = 0.0;
    return coef * gaussian_kl_grad(mr, lr, mm, ll, 1.0, scratch, sl);
  };
  const float h = 1e-3f;
  for (std::size_t k = 0; k < m.size(); ++k) {
    std::vector<float> up = m, down = m;
    up[k] += h;
    down[k] -= h;
    EXPECT_NEAR(g[k], (kl_at(up, l) - kl_at(down, l)) / (2.0 * h), 2e-3) << k;
  }
  for (std::size_t j = 0; j < 2; ++j) {
    std::vector<float> up = l, down = l;
    up[j] += h;
    down[j] -= h;
    EXPECT_NEAR(gl[j], (kl_at(m, up) - kl_at(m, down)) / (2.0 * h), 2e-3) << j;
  }
  // Identical distributions: zero KL, zero gradient.
  std::vector<float> z(6, 0.0f);
  double zl[2] = {};
  EXPECT_NEAR(gaussian_kl_grad(mr, lr, mr, lr, 1.0, z, zl), 0.0, 1e-9);
  EXPECT_NEAR(zl[0], 0.0, 1e-9);
}

}  // namespace
}  // namespace starling::learn

namespace starling {
namespace {

// A poisoned sample far in the reference policy's tail: once the policy moves, its log-ratio can
// pass float's exp range (88.7). The ratio is capped at exp(kMaxLogRatio) with no gradient through
// the cap, so the update stays finite (issue 18: a threshold-0 run died at iteration 502 with a
// non-finite policy gradient, 0 x inf). By hand, coef 1, three rows (per row 1/3):
//   log-ratio 120, A = -1, dual clip 3: max(min(-4.9e8, -1.2), -3) = -3, gradient 0
//   log-ratio 120, A = +1: min(4.9e8, 1.2) = 1.2, gradient 0
//   log-ratio 0,   A = +2: 2, d/dlogp = A ratio / 3 = 2/3
//   loss = -(-3 + 1.2 + 2) / 3 = -0.2 / 3
TEST(PpoLoss, ALogRatioPastFloatsExpRangeIsCappedWithNoGradient) {
  const std::vector<float> logp{120.0f, 120.0f, -0.5f}, logp_ref{0.0f, 0.0f, -0.5f}, adv{-1.0f, 1.0f, 2.0f};
  std::vector<float> d_logp(3, -7.0f);
  const learn::PolicyTerm t = learn::clipped_surrogate_grad(logp, logp_ref, adv, {}, 0.2, 3.0, 1.0, d_logp);
  EXPECT_NEAR(t.loss, -0.2 / 3.0, 1e-6);
  EXPECT_EQ(d_logp[0], 0.0f);
  EXPECT_EQ(d_logp[1], 0.0f);
  EXPECT_NEAR(d_logp[2], 2.0 / 3.0, 1e-6);
  EXPECT_TRUE(std::isfinite(t.approx_kl));
  EXPECT_NEAR(t.dual_clip_fraction, 1.0 / 3.0, 1e-12);
  // Just below the cap the gradient still flows where the branch passes it (A < 0, unclipped, no dual clip).
  const std::vector<float> below{19.0f};
  std::vector<float> d1(1);
  learn::clipped_surrogate_grad(below, std::vector<float>{0.0f}, std::vector<float>{-1.0f}, {}, 0.2, 0.0, 1.0, d1);
  EXPECT_NEAR(d1[0], -std::exp(19.0f), std::exp(19.0f) * 1e-5);
}

}  // namespace
}  // namespace starling
