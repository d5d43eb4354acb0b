// --precision: its resolution against the CPU's bf16 units, and bf16 networks: float32 master
// weights (a bf16 learner's checkpoint is an ordinary one), outputs near the fp32 networks' of the
// same seed, learning, and the same results twice for the same seed.
#include "core/errors.hpp"
#include "support/temp_dir.hpp"
#include "learn/learner.hpp"
#include "learn/precision.hpp"

#include <gtest/gtest.h>


#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace starling::learn {
namespace {

TEST(Precision, ResolvesAgainstTheCpusUnits) {
  const CpuBf16 none{}, avx{false, true}, both{true, true};
  EXPECT_EQ(resolve_precision("fp32", both).precision, Precision::Fp32);
  EXPECT_EQ(resolve_precision("fp32", both).record, "fp32 (asked for)");
  EXPECT_EQ(resolve_precision("auto", none).precision, Precision::Fp32);
  EXPECT_EQ(resolve_precision("auto", none).record, "fp32 (auto: the CPU has neither AMX-BF16 nor AVX512-BF16)");
  EXPECT_EQ(resolve_precision("auto", avx).precision, Precision::Bf16);
  EXPECT_EQ(resolve_precision("auto", avx).record, "bf16 (auto: the CPU has AVX512-BF16)");
  EXPECT_EQ(resolve_precision("auto", both).record, "bf16 (auto: the CPU has AMX-BF16, AVX512-BF16)");
  EXPECT_EQ(resolve_precision("bf16", both).precision, Precision::Bf16);
  EXPECT_THROW(resolve_precision("bf16", none), InputError);  // would be emulated
  EXPECT_THROW(resolve_precision("fp16", both), InputError);
  EXPECT_EQ(to_string(Precision::Bf16), "bf16");
}

LearnerDef small(Precision p) {
  LearnerDef def;
  def.obs_dim = 8;
  def.ppo.hidden = 64;
  def.ppo.lr = 3e-3;
  def.seed = 11;
  def.precision = p;
  return def;
}

// A one-step bandit rollout (as update_test): reward peaks at the action (0.5, -0.3).
Rollout bandit(Learner& learner, int n) {
  const int pd = learner.policy_dim();
  std::vector<float> obs(static_cast<std::size_t>(n * pd), 0.25f), a(static_cast<std::size_t>(n * 2)),
      lp(static_cast<std::size_t>(n)), v(static_cast<std::size_t>(n));
  learner.act(obs, n, a, lp);
  learner.values(obs, n, v);
  Rollout ro(pd, learner.critic_dim(), learner.heads());
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const float r = -(a[2 * k] - 0.5f) * (a[2 * k] - 0.5f) - (a[2 * k + 1] + 0.3f) * (a[2 * k + 1] + 0.3f);
    const std::span<const float> o{obs.data() + k * static_cast<std::size_t>(pd), static_cast<std::size_t>(pd)};
    ro.add(i, i, o, o, {a[2 * k], a[2 * k + 1]}, lp[k], {&v[k], 1}, {&r, 1});
    ro.end(i, true, {});
  }
  const std::vector<double> g = learner.gammas();
  ro.finish(g, 0.95);
  return ro;
}

TEST(Precision, Bf16NetworksStayNearFp32AndLearn) {
  Learner fp(small(Precision::Fp32)), bf(small(Precision::Bf16));
  std::vector<float> obs(16 * 8);
  for (std::size_t k = 0; k < obs.size(); ++k) obs[k] = static_cast<float>((k * 37) % 101) / 101.0f;
  std::vector<float> vf(16), vb(16);
  fp.values(obs, 16, vf);
  bf.values(obs, 16, vb);
  double worst = 0.0;
  for (std::size_t k = 0; k < 16; ++k) worst = std::max(worst, std::abs(static_cast<double>(vf[k]) - vb[k]));
  // bf16 keeps 8 significant bits: two tanh layers of 64 land within a few percent of fp32 here.
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(worst, 0.0) << "bf16 computed exactly what fp32 did: the hidden layers did not run in bf16";

  const std::vector<float> x(8, 0.25f);
  std::vector<float> mean(2);
  bf.policy_mean(x, 1, mean);
  const double before = std::hypot(mean[0] - 0.5, mean[1] + 0.3);
  for (int it = 0; it < 15; ++it) bf.update(bandit(bf, 1024), it, 0.0);
  bf.policy_mean(x, 1, mean);
  EXPECT_LT(std::hypot(mean[0] - 0.5, mean[1] + 0.3), 0.5 * before) << mean[0] << ", " << mean[1];

  // Master weights are float32: the bf16 learner's checkpoint loads into an fp32 learner.
  const testing::TempDir tmp("starling_precision");
  const std::string path = tmp.file("bf16.ckpt");
  bf.save(path, "x");
  Learner back(small(Precision::Fp32));
  EXPECT_EQ(back.load(path), "x");
  // Inference reuses each layer's bf16 casts until a parameter changes: after 15 updates the
  // learner's means equal, bit for bit, those of a fresh bf16 learner loaded from its checkpoint.
  Learner bf_back(small(Precision::Bf16));
  bf_back.load(path);
  std::vector<float> mean_bf_back(2);
  bf_back.policy_mean(x, 1, mean_bf_back);
  EXPECT_EQ(mean_bf_back, mean);
  std::vector<float> mean_back(2);
  back.policy_mean(x, 1, mean_back);
  EXPECT_NEAR(mean_back[0], mean[0], 0.02);
  EXPECT_NEAR(mean_back[1], mean[1], 0.02);
}

// The same seed twice gives the same policy bit for bit; another seed (other initial weights,
// samples and minibatches) another one, so the equality is the seed's doing.
TEST(Precision, Bf16IsReproducibleForTheSameSeed) {
  const auto trained_mean = [](std::uint64_t seed) {
    LearnerDef def = small(Precision::Bf16);
    def.seed = seed;
    Learner l(def);
    for (int it = 0; it < 2; ++it) l.update(bandit(l, 512), it, 0.0);
    std::vector<float> m(2);
    const std::vector<float> x(8, 0.25f);
    l.policy_mean(x, 1, m);
    return m;
  };
  const std::vector<float> first = trained_mean(11);
  EXPECT_EQ(trained_mean(11), first);
  EXPECT_NE(trained_mean(12), first);
}

}  // namespace
}  // namespace starling::learn
