// The algorithm registry and each algorithm's description (learn/algorithm.hpp): complete
// descriptions, unique names, and the per-head rewards, gammas and critic inputs each one hands
// the trainer, against hand-built neighbourhoods.
#include "core/errors.hpp"
#include "learn/algorithm.hpp"
#include "learn/learner.hpp"
#include "support/hood.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace starling::learn {
namespace {

// The neighbourhood of rewards_test (tests/support/hood.hpp), as the view an algorithm reads.
struct Hood : testing_hood::Hood {
  StepView view() const { return {reward, acted, offsets, rows}; }
};

std::vector<float> head_rewards(const char* name) {
  const Hood h;
  const AlgorithmSpec& spec = parse_algorithm(name).spec();
  std::vector<float> out(4 * static_cast<std::size_t>(spec.heads), -7.0f), scratch;
  spec.rewards(h.view(), out, scratch);
  return out;
}

TEST(Algorithm, RegistryHoldsTheFourStudyAlgorithmsCompletelyDescribed) {
  std::vector<std::string> names;
  for (const Algorithm& a : algorithms()) {
    const AlgorithmSpec& s = a.spec();
    names.emplace_back(s.name);
    EXPECT_FALSE(s.summary.empty()) << s.name;
    EXPECT_TRUE(s.gammas && s.rewards && s.critic_dim && s.update) << s.name;
    EXPECT_EQ(s.gammas(PpoDef{}, LcfDef{}).size(), static_cast<std::size_t>(s.heads)) << s.name;
    EXPECT_EQ(parse_algorithm(s.name), a);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"ippo", "ippo-local", "mfpo", "copo"}));
  EXPECT_EQ(algorithm_names(), "ippo, ippo-local, mfpo, copo");
  EXPECT_EQ(Algorithm{}, parse_algorithm("ippo"));  // the default
  try {
    parse_algorithm("mappo");
    FAIL() << "mappo parsed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(ippo, ippo-local, mfpo, copo)"), std::string::npos) << e.what();
  }
}

TEST(Algorithm, EachDescriptionsRewardsPerHead) {
  // ippo, mfpo: the own reward (rows that did not act are never read).
  for (const char* name : {"ippo", "mfpo"}) {
    const std::vector<float> r = head_rewards(name);
    EXPECT_EQ(std::vector<float>(r.begin(), r.begin() + 3), (std::vector<float>{1.0f, 2.0f, 4.0f})) << name;
  }
  // ippo-local: (1 + 2 + 4) / 3, (2 + 1) / 2, 4 alone.
  const std::vector<float> local = head_rewards("ippo-local");
  EXPECT_FLOAT_EQ(local[0], 7.0f / 3.0f);
  EXPECT_FLOAT_EQ(local[1], 1.5f);
  EXPECT_FLOAT_EQ(local[2], 4.0f);
  // copo, head-minor: own; neighbours' mean without self (0 alone); global mean over who acted.
  const std::vector<float> c = head_rewards("copo");
  const std::vector<float> expected{1, 3, 7.0f / 3.0f, 2, 1, 7.0f / 3.0f, 4, 0, 7.0f / 3.0f};
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_FLOAT_EQ(c[k], expected[k]) << "k=" << k;
}

TEST(Algorithm, GammasCriticInputsAndPolicyInputs) {
  PpoDef ppo;
  ppo.gamma = 0.9;
  LcfDef lcf;
  lcf.gamma_global = 0.5;
  // The study's discounts (docs/learning.md section 3): every head of the own, local or
  // neighbourhood reward by gamma; CoPO's global head by gamma_global.
  const std::map<std::string, std::vector<double>> study_gammas = {
      {"ippo", {0.9}}, {"ippo-local", {0.9}}, {"mfpo", {0.9}}, {"copo", {0.9, 0.9, 0.5}}};
  for (const Algorithm& a : algorithms()) {
    LearnerDef def;
    def.algorithm = a;
    def.obs_dim = 5;
    def.ppo.hidden = 4;
    def.lcf = lcf;
    def.ppo.gamma = 0.9;
    const Learner learner(def);
    const bool copo = a.name() == "copo";
    EXPECT_EQ(learner.policy_dim(), copo ? 6 : 5) << a.name();  // copo sees (lcf + 1) / 2 too
    EXPECT_EQ(learner.critic_dim(), a.name() == "mfpo" ? 2 * 5 + 2 : learner.policy_dim()) << a.name();
    EXPECT_EQ(learner.heads(), copo ? 3 : 1) << a.name();
    EXPECT_EQ(learner.gammas(), study_gammas.at(std::string(a.name()))) << a.name();
    EXPECT_EQ(a->uses_neighbourhoods, a.name() != "ippo") << a.name();
    EXPECT_EQ(a->critic_input != nullptr, a.name() == "mfpo") << a.name();
  }
  // mfpo's critic input is the MF input: [own obs, mean neighbour obs, mean neighbour action].
  const Hood h;
  const std::vector<float> obs{1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<float> act{0.1f, 0.2f, 0.3f, 0.4f, -0.5f, 0.6f, 9.0f, 9.0f};
  std::vector<float> out(4 * 6, -1.0f);
  parse_algorithm("mfpo")->critic_input(obs, 2, act, h.view(), out);
  const std::vector<float> row0{1, 2, 4, 5, -0.1f, 0.5f};
  for (std::size_t k = 0; k < row0.size(); ++k) EXPECT_NEAR(out[k], row0[k], 1e-6) << "k=" << k;
}

}  // namespace
}  // namespace starling::learn
