// bench: end-to-end training throughput (agent-steps per second: simulation + inference +
// update) of `ippo` and `copo` on the intersection at its full agent count (30 at reset, 38 batch
// rows), over 10 iterations of 1024 env steps, with one LibTorch thread (by default), no attacker and no
// store, in fp32 and (when the CPU has AMX-BF16 or AVX512-BF16) in bf16 (--precision). Prints the
// split (sim / inference / update seconds), the update's achieved FLOP rate against a plain
// torch::mm of the same width and precision measured in the same run, and the bf16 / fp32 ratios.
//
// FLOPs of the update, counted per agent sample (dense layers only; tanh, losses, Adam ignored):
//   MACs of an MLP in -> h -> h -> out:  m(in, out) = in*h + h*h + h*out   (h = 256)
//   forward = 2 m FLOPs, backward = 4 m (input and weight gradients), so 6 m per pass
//   PPO epochs:   epochs * 6 * (m(policy_dim, 2) + heads * m(critic_dim, 1))
//   CoPO LCF meta step (copo only): iters * 2 * 6 * m(policy_dim, 2) (J_global through the new
//   policy and log pi_old through the old one, each forward + backward)
// The baseline multiplies [512 x 256] x [256 x 256]: one hidden layer on one minibatch.
//
// Usage: learn_train_bench [iterations=10] [env_steps_per_iteration=1024] [only=NAME]
//   [torch_threads=1]
//   only: run just the configurations whose name (e.g. "ippo bf16 overlap") contains NAME, for
//   profiling one of them (perf record ... learn_train_bench 3 1024 "ippo bf16 overlap"); "" = all
//   torch_threads: --torch-threads of every run (with --overlap it is the update thread's count)
//   (prints a table; tee it into bench/results/learn_train.txt)
#ifdef STARLING_BENCH_LEARN
#include "env/environment.hpp"
#include "env/world.hpp"
#include "learn/learner.hpp"
#include "learn/precision.hpp"
#include "matmul_baseline.hpp"
#include "learn/trainer.hpp"
#include "seam/attacked_env.hpp"

#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace starling;

namespace {

double mlp_macs(int in, int hidden, int out) {
  return static_cast<double>(in) * hidden + static_cast<double>(hidden) * hidden + static_cast<double>(hidden) * out;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Totals {
  double sim = 0, inference = 0, update = 0, wall = 0, cpu = 0;
  std::int64_t agent_steps = 0, samples = 0;
};

Totals run(Environment& env, learn::Algorithm algorithm, learn::Precision precision, bool overlap, int iterations,
           int steps, int threads, double& flops_per_sample) {
  AttackedEnv seam(env, nullptr);
  TrainDef def;
  def.algorithm = algorithm;
  def.env_steps_per_iteration = steps;
  def.total_env_steps = static_cast<std::int64_t>(iterations) * steps;
  def.checkpoint_every = 10;  // train's default: with --overlap the pipeline drains every 10th iteration
  def.torch_threads = threads;
  def.precision = precision;
  def.overlap = overlap;
  def.seed = 1;
  Trainer trainer(seam, def, nullptr);
  const learn::Learner& l = trainer.learner();
  const int h = def.ppo.hidden;
  flops_per_sample = def.ppo.epochs * 6.0 * (mlp_macs(l.policy_dim(), h, 2) + l.heads() * mlp_macs(l.critic_dim(), h, 1));
  if (algorithm == learn::parse_algorithm("copo")) flops_per_sample += def.lcf.iters * 2.0 * 6.0 * mlp_macs(l.policy_dim(), h, 2);
  Totals t;
  std::int64_t before = 0;
  const double cpu0 = cpu_seconds();
  trainer.run([&](const IterationRecord& it) {
    const std::int64_t n = it.agent_steps - before;
    before = it.agent_steps;
    t.sim += it.sim_s;
    t.inference += it.inference_s;
    t.update += it.update_s;
    t.wall += static_cast<double>(n) / it.agent_steps_per_s;
    t.agent_steps += n;
    std::printf("  %-5s %s%s iteration %d: %lld agent-steps, sim %.2f s, inference %.2f s, update %.2f s, %.0f agent-steps/s\n",
                std::string(learn::to_string(algorithm)).c_str(), std::string(learn::to_string(precision)).c_str(),
                overlap ? " overlap" : "", it.iteration, static_cast<long long>(n), it.sim_s,
                it.inference_s, it.update_s, it.agent_steps_per_s);
    std::fflush(stdout);
  });
  t.samples = t.agent_steps;
  t.cpu = cpu_seconds() - cpu0;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const int iterations = argc > 1 ? std::atoi(argv[1]) : 10;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 1024;
  const std::string only = argc > 3 ? argv[3] : "";
  const int threads = argc > 4 ? std::atoi(argv[4]) : 1;
  const std::string dir = std::string(STARLING_SOURCE_DIR) + "/sumo_scenarios/intersection";
  EnvDef env_def;
  env_def.seed = 1;
  World world = open_world(dir, env_def);
  Environment& env = *world.env;

  const learn::ResolvedPrecision bf = learn::resolve_precision("auto");
  const bool have_bf16 = bf.precision == learn::Precision::Bf16;

  // The dense baselines, before and after the runs (the machine may be shared).
  constexpr int kReps = 200;
  const double mm_flops = 2.0 * 512 * 256 * 256 * kReps;
  auto mm_rate = [&](bool bf16) { return mm_flops / bench::matmul_seconds(512, 256, 256, kReps, 1, bf16); };
  const double mm32_before = mm_rate(false), mm16_before = have_bf16 ? mm_rate(true) : 0.0;

  std::printf("learn_train_bench: intersection, %d agents at reset, %d batch rows, %d iterations x %d env steps, %d torch thread(s)\n"
              "precision auto here: %s\n",
              env.agents(), env.capacity(), iterations, steps, threads, bf.record.c_str());
  struct Row {
    std::string name;
    learn::Precision precision;
    bool overlap;
    Totals t;
    double fps;
  };
  // Per algorithm: fp32 synchronous (the baseline), bf16 synchronous, and both precisions with
  // --overlap. 10 iterations with train's checkpoint interval of 10 are one whole cycle of a long
  // run: a first collection without an update beside it, 9 collections overlapped with the update
  // of the one before, and the 10th iteration's update after it (the drain before a checkpoint).
  std::vector<Row> rows;
  for (const char* algo : {"ippo", "copo"}) {
    for (bool overlap : {false, true}) {
      for (learn::Precision p : {learn::Precision::Fp32, learn::Precision::Bf16}) {
        if (p == learn::Precision::Bf16 && !have_bf16) continue;
        const std::string name = std::string(algo) + " " + std::string(learn::to_string(p)) + (overlap ? " overlap" : "");
        if (!only.empty() && name.find(only) == std::string::npos) continue;
        Row r{algo, p, overlap, {}, 0};
        r.t = run(env, learn::parse_algorithm(algo), p, overlap, iterations, steps, threads, r.fps);
        rows.push_back(r);
      }
    }
  }
  const double mm32_after = mm_rate(false), mm16_after = have_bf16 ? mm_rate(true) : 0.0;
  const double mm32 = 0.5 * (mm32_before + mm32_after), mm16 = 0.5 * (mm16_before + mm16_after);

  std::printf("\ntorch::mm [512x256]x[256x256] fp32: %.1f GFLOP/s (before %.1f, after %.1f)\n", mm32 * 1e-9,
              mm32_before * 1e-9, mm32_after * 1e-9);
  if (have_bf16) {
    std::printf("torch::mm [512x256]x[256x256] bf16: %.1f GFLOP/s (before %.1f, after %.1f), %.2f x fp32\n", mm16 * 1e-9,
                mm16_before * 1e-9, mm16_after * 1e-9, mm16 / mm32);
  }
  std::printf("\n%-18s %12s %14s %14s %8s %8s %12s %9s %8s %14s %10s %12s %8s\n", "algo", "agent-steps", "agent-steps/s",
              "agent-steps/s", "wall s", "sim s", "inference s", "update s", "other s", "ms/env-step", "update", "GFLOP/s", "vs mm");
  std::printf("%-18s %12s %14s %14s %8s %8s %12s %9s %8s %14s %10s %12s %8s\n", "", "", "(end to end)", "(per CPU s)", "", "", "", "",
              "(note)", "(inference)", "MFLOP/smp", "(update)", "(same prec.)");
  auto rate = [](const Row& r) { return static_cast<double>(r.t.agent_steps) / r.t.wall; };
  for (const Row& r : rows) {
    const double gflops = r.fps * static_cast<double>(r.t.samples) / r.t.update * 1e-9;
    const double mm = r.precision == learn::Precision::Bf16 ? mm16 : mm32;
    const std::string name = r.name + " " + std::string(learn::to_string(r.precision)) + (r.overlap ? " overlap" : "");
    // other: bookkeeping (records, tallies, the rollout's GAE in fp32 ...) and, with --overlap, the
    // waits for an update that outlasted its collection; the update itself is off this thread then.
    const double other = r.t.wall - r.t.sim - r.t.inference - (r.overlap ? 0.0 : r.t.update);
    std::printf("%-18s %12lld %14.0f %14.0f %8.2f %8.2f %12.2f %9.2f %8.2f %14.3f %10.2f %12.1f %8.2f\n", name.c_str(),
                static_cast<long long>(r.t.agent_steps), rate(r), static_cast<double>(r.t.agent_steps) / r.t.cpu, r.t.wall,
                r.t.sim, r.t.inference, r.t.update, other, r.t.inference / (iterations * steps) * 1e3, r.fps * 1e-6, gflops,
                gflops / (mm * 1e-9));
  }
  std::printf("\nagainst the fp32 synchronous run of the same algorithm, same process:\n");
  for (const Row& r : rows) {
    const Row* base = nullptr;
    for (const Row& b : rows) {
      if (b.name == r.name && b.precision == learn::Precision::Fp32 && !b.overlap) base = &b;
    }
    if (base == &r || !base) continue;
    std::printf("  %-5s %s%s: end to end %.2f x, update time %.2f x, inference time %.2f x\n", r.name.c_str(),
                std::string(learn::to_string(r.precision)).c_str(), r.overlap ? " overlap" : "", rate(r) / rate(*base),
                r.t.update / base->t.update, r.t.inference / base->t.inference);
  }
  // The cost of one 1M-env-step run at this run's agent-steps per env step and these rates.
  std::printf("\none 1M-env-step run at these rates (wall hours on this machine, as loaded now):\n");
  for (const Row& r : rows) {
    const double per_env_step = static_cast<double>(r.t.agent_steps) / (static_cast<double>(iterations) * steps);
    std::printf("  %-5s %s%s: %.2f h\n", r.name.c_str(), std::string(learn::to_string(r.precision)).c_str(),
                r.overlap ? " overlap" : "", 1e6 * per_env_step / rate(r) / 3600.0);
  }
  std::printf("\nwall-clock rates; 'per CPU s' divides by the process's CPU time (all its threads), which a shared\n"
              "machine disturbs less; 'other s' = wall - sim - inference - update (synchronous) or wall - sim -\n"
              "inference (--overlap: the update runs beside them, so this is bookkeeping plus waiting for it)\n");
  std::printf("goals (issue 10): ippo >= 15000 and copo >= 8000 agent-steps/s end to end; update >= 0.4 x the bf16 matmul rate\n");
  return 0;
}
#else
#include <cstdio>
int main() {
  std::puts("learn_train_bench: built without starling_learn; link it and define STARLING_BENCH_LEARN in bench/CMakeLists.txt");
  return 0;
}
#endif
