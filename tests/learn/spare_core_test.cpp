// The update's spare core (learn/spare_core.hpp): fork's halves run on the helper when one
// waits and on the caller when none does, errors come back to the caller, and an update split
// across two threads leaves the learner bit for bit where one thread leaves it, for every
// algorithm in both precisions.
#include "core/errors.hpp"
#include "learn/learner.hpp"
#include "learn/spare_core.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace starling::learn {
namespace {

using namespace std::chrono_literals;

// Runs help() on a thread of its own until the fixture ends.
struct Helper {
  SpareCore& spare;
  std::thread thread;
  explicit Helper(SpareCore& s) : spare(s) {
    spare.open();
    thread = std::thread([this] { spare.help(); });
  }
  ~Helper() {
    spare.close();
    thread.join();
  }
};

TEST(SpareCore, WithoutAHelperTheCallerRunsBothHalvesInOrder) {
  SpareCore spare;
  std::vector<int> order;
  const auto caller = std::this_thread::get_id();
  std::thread::id ran_b;
  spare.fork([&] { order.push_back(1); }, [&] {
    order.push_back(2);
    ran_b = std::this_thread::get_id();
  });
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
  EXPECT_EQ(ran_b, caller);
  EXPECT_EQ(spare.helped(), 0);
  spare.close();
  spare.help();  // closed: returns at once
}

TEST(SpareCore, AWaitingHelperTakesTheSecondHalf) {
  SpareCore spare;
  Helper helper(spare);
  // a waits (up to 10 s) until b has started, which only another thread can do meanwhile.
  std::atomic<bool> b_started{false};
  std::thread::id ran_b;
  bool a_saw_b = false;
  spare.fork(
      [&] {
        const auto until = std::chrono::steady_clock::now() + 10s;
        while (!b_started && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(100us);
        a_saw_b = b_started;
      },
      [&] {
        ran_b = std::this_thread::get_id();
        b_started = true;
      });
  EXPECT_TRUE(a_saw_b);
  EXPECT_EQ(ran_b, helper.thread.get_id());
  EXPECT_EQ(spare.helped(), 1);
  // Many forks in a row: each half exactly once, wherever it ran.
  int a_runs = 0;
  std::atomic<int> b_runs{0};
  for (int k = 0; k < 200; ++k) spare.fork([&] { ++a_runs; }, [&] { ++b_runs; });
  EXPECT_EQ(a_runs, 200);
  EXPECT_EQ(b_runs, 200);
}

TEST(SpareCore, EitherHalfsErrorReachesTheCallerAfterBothStopped) {
  SpareCore spare;
  Helper helper(spare);
  std::atomic<bool> b_started{false}, b_done{false};
  // a throws while the helper still runs b: fork waits for b to end, then rethrows a's error.
  try {
    spare.fork(
        [&] {
          const auto until = std::chrono::steady_clock::now() + 10s;
          while (!b_started && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(100us);
          throw std::runtime_error("a failed");
        },
        [&] {
          b_started = true;
          std::this_thread::sleep_for(50ms);
          b_done = true;
        });
    FAIL() << "fork returned";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "a failed");
  }
  EXPECT_TRUE(b_done);
  // b throws on the helper: the caller gets it.
  EXPECT_THROW(spare.fork([] {}, [] { throw SimulationError("b failed"); }), SimulationError);
  // b throws on the caller (nobody helps): the caller gets it too.
  SpareCore alone;
  EXPECT_THROW(alone.fork([] {}, [] { throw SimulationError("b failed"); }), SimulationError);
}

// A rollout of `agents` trajectories of `steps` steps with varied observations and rewards, its
// actions and values from `collector` (so the learners under test draw nothing before updating).
Rollout make_rollout(Learner& collector, int agents, int steps) {
  const int pd = collector.policy_dim(), cd = collector.critic_dim(), heads = collector.heads();
  Rollout ro(pd, cd, heads);
  std::vector<float> obs(static_cast<std::size_t>(agents * pd)), cobs(static_cast<std::size_t>(agents * cd));
  std::vector<float> a(static_cast<std::size_t>(agents * 2)), lp(static_cast<std::size_t>(agents));
  std::vector<float> v(static_cast<std::size_t>(agents * heads)), r(static_cast<std::size_t>(heads));
  for (int t = 0; t < steps; ++t) {
    for (std::size_t j = 0; j < obs.size(); ++j) obs[j] = std::sin(0.37f * static_cast<float>(j) + 0.11f * static_cast<float>(t));
    for (std::size_t j = 0; j < cobs.size(); ++j) cobs[j] = std::cos(0.23f * static_cast<float>(j) - 0.05f * static_cast<float>(t));
    collector.act(obs, agents, a, lp);
    collector.values(cobs, agents, v);
    for (int i = 0; i < agents; ++i) {
      const auto k = static_cast<std::size_t>(i);
      for (int h = 0; h < heads; ++h) r[static_cast<std::size_t>(h)] = -std::abs(a[2 * k] - 0.3f * static_cast<float>(h)) - a[2 * k + 1] * a[2 * k + 1];
      const float lcf = collector.heads() == 3 ? std::tanh(0.1f * static_cast<float>(i - agents / 2)) : 0.0f;
      ro.add(i, i, {obs.data() + k * static_cast<std::size_t>(pd), static_cast<std::size_t>(pd)},
             {cobs.data() + k * static_cast<std::size_t>(cd), static_cast<std::size_t>(cd)}, {a[2 * k], a[2 * k + 1]}, lp[k],
             {v.data() + k * static_cast<std::size_t>(heads), static_cast<std::size_t>(heads)}, r, lcf);
      if (t + 1 == steps) ro.end(i, i % 3 == 0, {v.data() + k * static_cast<std::size_t>(heads), static_cast<std::size_t>(heads)});
    }
  }
  const std::vector<double> g = collector.gammas();
  ro.finish(g, collector.def().ppo.lambda);
  return ro;
}

void expect_same_stats(const UpdateStats& x, const UpdateStats& y, const std::string& what) {
  EXPECT_EQ(x.policy_loss, y.policy_loss) << what;
  EXPECT_EQ(x.value_loss, y.value_loss) << what;
  EXPECT_EQ(x.entropy, y.entropy) << what;
  EXPECT_EQ(x.approx_kl, y.approx_kl) << what;
  EXPECT_EQ(x.clip_fraction, y.clip_fraction) << what;
  EXPECT_EQ(x.policy_grad_norm, y.policy_grad_norm) << what;
  EXPECT_EQ(x.value_grad_norm, y.value_grad_norm) << what;
  EXPECT_EQ(x.lcf_mean, y.lcf_mean) << what;
  EXPECT_EQ(x.lcf_std, y.lcf_std) << what;
  EXPECT_EQ(x.lcf_grad_value, y.lcf_grad_value) << what;
  EXPECT_EQ(x.minibatches, y.minibatches) << what;
}

TEST(SpareCore, AnUpdateSplitAcrossTwoThreadsEqualsOneThreadsBitForBit) {
  for (const Algorithm algorithm : algorithms()) {
    for (const Precision precision : {Precision::Fp32, Precision::Bf16}) {
      const std::string what = std::string(algorithm.name()) + (precision == Precision::Bf16 ? " bf16" : " fp32");
      LearnerDef def;
      def.algorithm = algorithm;
      def.obs_dim = 24;
      def.precision = precision;
      def.torch_threads = 1;
      def.seed = 9;
      def.ppo.minibatch = 256;
      def.ppo.epochs = 3;
      def.decoupled = precision == Precision::Bf16;  // the overlap's update too
      Learner collector(def), one(def), two(def);
      SpareCore spare;
      two.set_spare_core(&spare);
      const Helper helper(spare);
      for (int iteration = 1; iteration <= 2; ++iteration) {
        const Rollout ro = make_rollout(collector, 48, 24);  // 1152 transitions, 5 minibatches
        const UpdateStats a = one.update(ro, iteration, 0.1 * iteration);
        const UpdateStats b = two.update(ro, iteration, 0.1 * iteration);
        expect_same_stats(a, b, what + ", update " + std::to_string(iteration));
        collector.copy_weights_from(one);
      }
      // Every network and the LCF where one thread left them.
      const Rollout probe = make_rollout(collector, 16, 1);
      const int rows = static_cast<int>(probe.size());
      std::vector<float> ma(static_cast<std::size_t>(rows * 2)), mb(ma.size());
      one.policy_mean(probe.policy_obs(), rows, ma);
      two.policy_mean(probe.policy_obs(), rows, mb);
      EXPECT_EQ(ma, mb) << what;
      std::vector<float> va(static_cast<std::size_t>(rows * one.heads())), vb(va.size());
      one.values(probe.critic_obs(), rows, va);
      two.values(probe.critic_obs(), rows, vb);
      EXPECT_EQ(va, vb) << what;
      EXPECT_EQ(one.log_std(), two.log_std()) << what;
      EXPECT_EQ(one.lcf_parameters(), two.lcf_parameters()) << what;
      // The helper did take halves (each update forks once per minibatch; copo's meta step more):
      // 30 forks with a waiting helper, each half a network's forward and backward.
      EXPECT_GT(spare.helped(), 0) << what;
    }
  }
}

}  // namespace
}  // namespace starling::learn
