// The Gaussian policy and the value nets: log-prob and entropy against the formula,
// orthogonal initialisation, and the learner's batch inference.
#include "learn/learner.hpp"
#include "support/learn_probe.hpp"

#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

namespace starling::learn {
namespace {

double gaussian_formula(const std::vector<double>& mu, const std::vector<double>& log_std,
                        const std::vector<double>& a) {
  double lp = 0.0;
  for (std::size_t j = 0; j < mu.size(); ++j) {
    const double s = std::exp(log_std[j]);
    lp += -(a[j] - mu[j]) * (a[j] - mu[j]) / (2 * s * s) - std::log(s) - 0.5 * std::log(2 * std::numbers::pi);
  }
  return lp;
}

TEST(Policy, LogProbMatchesTheDiagonalGaussianFormula) {
  const std::vector<float> mean{0.1f, -0.2f, 0.0f, 0.0f};
  const std::vector<float> log_std{0.0f, -0.5f};
  const std::vector<float> action{0.5f, 0.3f, 0.0f, 0.0f};
  const auto lp = probe::gaussian_log_prob(mean, log_std, action, 2);
  ASSERT_EQ(lp.size(), 2u);
  EXPECT_NEAR(lp[0], gaussian_formula({0.1, -0.2}, {0.0, -0.5}, {0.5, 0.3}), 1e-5);
  EXPECT_NEAR(lp[1], gaussian_formula({0.0, 0.0}, {0.0, -0.5}, {0.0, 0.0}), 1e-5);
  // Entropy = sum_j log sigma_j + (1 + log 2 pi) / 2
  EXPECT_NEAR(probe::gaussian_entropy(log_std), -0.5 + 1.0 + std::log(2 * std::numbers::pi), 1e-5);
}

// W W^T (rows orthonormal, out <= in) or W^T W (columns orthonormal, out >= in) = gain^2 I.
void expect_orthogonal(const probe::Layer& l, double gain, const char* what) {
  const bool rows = l.out <= l.in;
  const int n = rows ? l.out : l.in;
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double dot = 0.0;
      const int m = rows ? l.in : l.out;
      for (int k = 0; k < m; ++k) {
        const float x = rows ? l.weight[static_cast<std::size_t>(i * l.in + k)] : l.weight[static_cast<std::size_t>(k * l.in + i)];
        const float y = rows ? l.weight[static_cast<std::size_t>(j * l.in + k)] : l.weight[static_cast<std::size_t>(k * l.in + j)];
        dot += static_cast<double>(x) * y;
      }
      worst = std::max(worst, std::abs(dot - (i == j ? gain * gain : 0.0)));
    }
  }
  EXPECT_LT(worst, 1e-4 * std::max(1.0, gain * gain)) << what;
  for (float b : l.bias) EXPECT_EQ(b, 0.0f) << what;
}

TEST(Policy, OrthogonalInitWithThePpoGains) {
  const auto policy = probe::initial_layers("policy", 91, 256, 3);
  ASSERT_EQ(policy.size(), 3u);
  EXPECT_EQ(policy[0].out, 256);
  EXPECT_EQ(policy[0].in, 91);
  EXPECT_EQ(policy[2].out, 2);
  expect_orthogonal(policy[0], std::sqrt(2.0), "policy fc1 (256 x 91)");
  expect_orthogonal(policy[1], std::sqrt(2.0), "policy fc2 (256 x 256, square)");
  expect_orthogonal(policy[2], 0.01, "policy head");
  const auto value = probe::initial_layers("value", 184, 256, 4);
  expect_orthogonal(value[0], std::sqrt(2.0), "value fc1");
  expect_orthogonal(value[1], std::sqrt(2.0), "value fc2");
  expect_orthogonal(value[2], 1.0, "value head");
  EXPECT_EQ(probe::policy_initial_log_std(91, 256, 0.0, 1), (std::vector<float>{0.0f, 0.0f}));
  EXPECT_EQ(probe::policy_initial_log_std(91, 256, -0.5, 1), (std::vector<float>{-0.5f, -0.5f}));
}

TEST(Policy, SameSeedSameNetworksOtherSeedOtherNetworks) {
  EXPECT_EQ(probe::initial_layers("policy", 5, 8, 11)[0].weight, probe::initial_layers("policy", 5, 8, 11)[0].weight);
  EXPECT_NE(probe::initial_layers("policy", 5, 8, 11)[0].weight, probe::initial_layers("policy", 5, 8, 12)[0].weight);
}

TEST(Policy, LearnerBatchInferenceSamplesAroundTheMeanWithItsLogProb) {
  LearnerDef def;
  def.algorithm = parse_algorithm("copo");
  def.obs_dim = 4;
  def.ppo.hidden = 16;
  Learner learner(def);
  EXPECT_EQ(learner.policy_dim(), 5);
  EXPECT_EQ(learner.critic_dim(), 5);
  EXPECT_EQ(learner.heads(), 3);
  EXPECT_EQ(learner.gammas(), (std::vector<double>{0.99, 0.99, 1.0}));
  const int rows = 3;
  std::vector<float> obs(rows * 5);
  for (std::size_t k = 0; k < obs.size(); ++k) obs[k] = static_cast<float>(k) * 0.1f;
  std::vector<float> a(rows * 2), lp(rows), mean(rows * 2), lp2(rows);
  learner.act(obs, rows, a, lp);
  learner.policy_mean(obs, rows, mean);
  learner.log_prob(obs, a, rows, lp2);
  const auto ls = learner.log_std();
  for (int r = 0; r < rows; ++r) {
    const auto k = static_cast<std::size_t>(r);
    EXPECT_NEAR(lp[k], gaussian_formula({mean[2 * k], mean[2 * k + 1]}, {ls[0], ls[1]}, {a[2 * k], a[2 * k + 1]}), 1e-4);
    EXPECT_NEAR(lp[k], lp2[k], 1e-5);
    EXPECT_LT(std::abs(mean[2 * k]), 0.1f);  // head gain 0.01: initial means near 0
  }
  std::vector<float> det(rows * 2);
  learner.act(obs, rows, det, lp, /*deterministic=*/true);
  EXPECT_EQ(det, mean);
  std::vector<float> v(rows * 3);
  learner.values(obs, rows, v);
  for (float x : v) EXPECT_TRUE(std::isfinite(x));
  EXPECT_NEAR(learner.lcf().mean, 0.0, 1e-9);
  EXPECT_NEAR(learner.lcf().std, 0.1, 1e-6);
}

// torch_threads also holds OpenBLAS's own pool (when LibTorch runs on OpenBLAS), which
// torch::set_num_threads leaves at one spinning thread per core.
TEST(Policy, TorchThreadsAlsoHoldsOpenBlasThreads) {
  void* get = ::dlsym(RTLD_DEFAULT, "openblas_get_num_threads");
  if (!get) GTEST_SKIP() << "LibTorch does not run on OpenBLAS here";
  int (*get_threads)() = nullptr;
  std::memcpy(&get_threads, &get, sizeof get);
  LearnerDef def;
  def.obs_dim = 4;
  def.ppo.hidden = 8;
  def.torch_threads = 1;
  const Learner learner(def);
  EXPECT_EQ(get_threads(), 1);
}

TEST(Policy, AlgorithmNamesRoundTrip) {
  for (Algorithm a : algorithms()) {
    EXPECT_EQ(parse_algorithm(to_string(a)), a);
  }
  EXPECT_THROW(parse_algorithm("mappo"), std::runtime_error);
  LearnerDef mf;
  mf.algorithm = parse_algorithm("mfpo");
  mf.obs_dim = 91;
  mf.ppo.hidden = 8;
  Learner learner(mf);
  EXPECT_EQ(learner.critic_dim(), 184);
  EXPECT_EQ(learner.policy_dim(), 91);
}

}  // namespace
}  // namespace starling::learn
