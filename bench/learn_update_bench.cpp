// bench: the PPO update's floating-point rate against a plain torch::mm of the same width in the
// same run. The update does 5 epochs of minibatch forward + backward passes through the policy
// and value MLPs (256 x 256 tanh); its dense work is ~6 * samples * epochs * sum over nets of
// (in * h + h * h + h * out) FLOPs (forward 2x, backward 4x the multiply-adds). The baseline
// multiplies [512 x 256] x [256 x 256] matrices, the shape of a hidden layer on one minibatch.
// A ratio well below 1 means overhead (small kernels, autograd, Adam, indexing) dominates.
//
// Needs starling_learn, which bench/CMakeLists.txt links to learn_*_bench targets together with
// the definition STARLING_BENCH_LEARN; without it this builds as a stub that says so.
#ifdef STARLING_BENCH_LEARN
#include "learn/learner.hpp"
#include "matmul_baseline.hpp"
#include "learn/rollout.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

namespace {

using namespace starling::learn;

constexpr int kObs = 91, kHidden = 256, kMinibatch = 512;

double mlp_macs(int in, int out) { return static_cast<double>(in) * kHidden + static_cast<double>(kHidden) * kHidden + static_cast<double>(kHidden) * out; }

// A synthetic finished rollout: `samples` one-step agent-episodes with random-ish obs.
Rollout make_rollout(const Learner& learner, int samples) {
  Rollout ro(learner.policy_dim(), learner.critic_dim(), learner.heads());
  std::vector<float> obs(static_cast<std::size_t>(learner.policy_dim())), cobs(static_cast<std::size_t>(learner.critic_dim()));
  std::vector<float> v(static_cast<std::size_t>(learner.heads()), 0.0f), r(v.size());
  for (int i = 0; i < samples; ++i) {
    for (std::size_t j = 0; j < obs.size(); ++j) obs[j] = static_cast<float>((i * 31 + static_cast<int>(j) * 7) % 100) / 100.0f;
    for (std::size_t j = 0; j < cobs.size(); ++j) cobs[j] = obs[j % obs.size()];
    for (std::size_t h = 0; h < r.size(); ++h) r[h] = static_cast<float>(i % 13) - 6.0f;
    ro.add(i % 48, i, obs, cobs, {0.1f, -0.2f}, -1.8f, v, r, 0.0f);
    ro.end(i % 48, true, {});
  }
  const std::vector<double> g = learner.gammas();
  ro.finish(g, 0.95);
  return ro;
}

void BM_PpoUpdate(benchmark::State& state) {
  const Algorithm algorithm = algorithms()[static_cast<std::size_t>(state.range(0))];  // registry order
  const int samples = static_cast<int>(state.range(1));
  LearnerDef def;
  def.algorithm = algorithm;
  def.precision = state.range(2) != 0 ? Precision::Bf16 : Precision::Fp32;
  if (state.range(3) >= 0) def.lcf.iters = static_cast<int>(state.range(3));  // copo: its LCF meta step's passes
  def.obs_dim = kObs;
  def.torch_threads = 1;
  Learner learner(def);
  const Rollout ro = make_rollout(learner, samples);
  double macs = mlp_macs(learner.policy_dim(), 2) + learner.heads() * mlp_macs(learner.critic_dim(), 1);
  const double flops = 6.0 * macs * samples * def.ppo.epochs;
  int it = 0;
  for (auto _ : state) benchmark::DoNotOptimize(learner.update(ro, ++it, 0.0));
  state.counters["FLOP/s"] = benchmark::Counter(flops, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples) * def.ppo.epochs,
                                                   benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(std::string(to_string(algorithm)) + (state.range(2) != 0 ? " bf16" : " fp32") +
                 (state.range(3) >= 0 ? " lcf-iters " + std::to_string(state.range(3)) : std::string()));
}
BENCHMARK(BM_PpoUpdate)
    ->Args({0, 8192, 0, -1})  // ippo, fp32
    ->Args({2, 8192, 0, -1})  // mfpo, fp32
    ->Args({3, 8192, 0, -1})  // copo, fp32
    ->Args({3, 8192, 0, 0})   // copo, fp32, without the LCF meta step (its cost is the difference)
    ->Args({0, 8192, 1, -1})  // ippo, bf16
    ->Args({3, 8192, 1, -1})  // copo, bf16
    ->Args({3, 8192, 1, 0})   // copo, bf16, without the LCF meta step
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Baseline: the same width as one hidden layer on one minibatch.
void BM_TorchMm(benchmark::State& state) {
  constexpr int reps = 50;
  for (auto _ : state) {
    const double s = starling::bench::matmul_seconds(kMinibatch, kHidden, kHidden, reps, 1);
    state.SetIterationTime(s);
  }
  state.counters["FLOP/s"] = benchmark::Counter(2.0 * kMinibatch * kHidden * kHidden * reps,
                                                benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TorchMm)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
#else
#include <cstdio>
int main() {
  std::puts("learn_update_bench: built without starling_learn; link it and define STARLING_BENCH_LEARN in bench/CMakeLists.txt");
  return 0;
}
#endif
