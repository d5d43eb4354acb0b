// The attacker's cost per environment step at full agent count, as a ratio to the step without
// it. Measured inside one run (so both see the same traffic): the seam times its attacker part
// (black-box view, neighbour lists, apply, bookkeeping); the rest of the step is the env step.
// Usage: attack_bench [steps=400] [rounds=3]
#include "drivers/drivers.hpp"
#include "env/world.hpp"
#include "seam/attacked_env.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace starling;

namespace {

struct Split { double step_s = 0, attacker_s = 0; };

Split run_steps(const std::string& scenario, int steps) {
  EnvDef def;
  def.seed = 1;
  World world = open_world(std::string(STARLING_SOURCE_DIR) + "/sumo_scenarios/" + scenario, def);
  Environment& env = *world.env;
  AttackDef ad;
  ad.action = AttackAction::AntiCorrelated;
  ad.target_mode = TargetMode::Persistent;
  ad.threshold = 0;  // fire whenever the target has any neighbour: the attacker's worst case
  Attacker attacker(ad, env.agents());
  AttackedEnv seam(env, &attacker);
  LaneKeeperDriver driver;
  StepBatch batch;
  std::vector<Action> proposed(static_cast<std::size_t>(env.capacity())), recorded(proposed.size());
  seam.reset(0, batch);
  double secs = 0;
  for (int k = 0; k < steps && !env.episode_done(); ++k) {
    driver.act(env, batch, proposed);
    const auto t0 = std::chrono::steady_clock::now();
    seam.step(proposed, batch, recorded);
    secs += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return Split{secs / steps, seam.attacker_seconds() / steps};
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 400;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 3;
  std::printf("Attacker cost per env step (anti-correlated, persistent, threshold 0 = fires whenever the target has a neighbour), %d steps x %d rounds\n\n", steps, rounds);
  std::printf("%-14s %14s %16s %10s\n", "scenario", "env ms/step", "attacker ms/step", "overhead");
  for (const char* name : {"intersection", "roundabout", "bottleneck"}) {
    Split total;
    for (int r = 0; r < rounds; ++r) {
      const Split s = run_steps(name, steps);
      total.step_s += s.step_s;
      total.attacker_s += s.attacker_s;
    }
    const double env_only = total.step_s - total.attacker_s;
    std::printf("%-14s %14.3f %16.4f %9.2f%%\n", name, 1e3 * env_only / rounds, 1e3 * total.attacker_s / rounds,
                100.0 * total.attacker_s / env_only);
  }
  return 0;
}
