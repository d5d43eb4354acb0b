// tests/python: the C++ side of the Python API's observation test. Plays one env episode through
// the seam (optionally attacked) with the scripted actions of python_actions() below and prints,
// per step, every live agent's observation, so pytest can compare the Python env's with them.
//   obs_dump SCENARIO SEED EPISODE AGENTS HORIZON STEPS ATTACK
// Output: one line per live agent and step: "step agent_id o0 o1 ... o90" (%.9g: float32 exact).
#include "attack/attacker.hpp"
#include "env/world.hpp"
#include "seam/attacked_env.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace {

// Exact in binary floating point, so Python computes the same doubles (tests/python/test_obs_match_cpp.py).
starling::Action python_actions(std::int64_t agent_id, int step) {
  return {static_cast<double>((agent_id * 7 + step * 3) % 11 - 5) / 8.0,
          static_cast<double>((agent_id * 5 + step) % 7 - 2) / 4.0};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace starling;
  if (argc != 8) {
    std::fprintf(stderr, "usage: obs_dump SCENARIO SEED EPISODE AGENTS HORIZON STEPS ATTACK\n");
    return 2;
  }
  EnvDef def;
  def.seed = std::strtoull(argv[2], nullptr, 10);
  const int episode = std::atoi(argv[3]);
  def.agents = std::atoi(argv[4]);
  def.horizon_steps = std::atoi(argv[5]);
  const int steps = std::atoi(argv[6]);
  const std::string attack = argv[7];
  World world = open_world(argv[1], def);
  std::unique_ptr<Attacker> attacker;
  if (attack != "none") {
    AttackDef a;
    a.action = parse_attack_action(attack);
    a.threshold = 0;
    a.seed = def.seed;
    attacker = std::make_unique<Attacker>(a, world.env->agents());
  }
  AttackedEnv seam(*world.env, attacker.get());
  StepBatch batch;
  seam.reset(episode, batch);
  std::vector<Action> proposed(static_cast<std::size_t>(world.env->capacity())), recorded(proposed.size());
  auto dump = [&](int step) {
    for (int r = 0; r < batch.capacity; ++r) {
      if (!batch.alive[r]) continue;
      std::printf("%d %lld", step, static_cast<long long>(batch.agent_id[r]));
      for (int k = 0; k < batch.obs_dim; ++k) std::printf(" %.9g", static_cast<double>(batch.obs_row(r)[k]));
      std::printf("\n");
    }
  };
  dump(0);
  for (int t = 1; t <= steps && !world.env->episode_done(); ++t) {
    for (int r = 0; r < batch.capacity; ++r) {
      if (batch.alive[r]) proposed[static_cast<std::size_t>(r)] = python_actions(batch.agent_id[r], t);
    }
    seam.step(proposed, batch, recorded);
    dump(t);
  }
  return 0;
}
