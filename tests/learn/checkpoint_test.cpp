// Learner checkpoints: a round trip restores networks, normaliser, LCF, RNG and the caller's
// state; a checkpoint of another algorithm or observation size, or a corrupt file, is an InputError.
#include "core/errors.hpp"
#include "learn/learner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace starling::learn {
namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("starling_learn_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

LearnerDef copo_def(int obs_dim, std::uint64_t seed) {
  LearnerDef def;
  def.algorithm = Algorithm::Copo;
  def.obs_dim = obs_dim;
  def.ppo.hidden = 16;
  def.seed = seed;
  return def;
}

TEST(Checkpoint, RoundTripRestoresEverything) {
  Learner a(copo_def(3, 1));
  const std::vector<float> raw{1, 2, 3, 4, 5, 7};
  a.update_normaliser(raw, 2, {});
  const std::string path = temp_path("roundtrip.pt");
  a.save(path, "iteration=12");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  Learner b(copo_def(3, 2));  // other seed: other weights until loaded
  EXPECT_EQ(b.load(path), "iteration=12");
  const std::vector<float> obs{0.1f, 0.2f, 0.3f, 0.5f, -0.4f, 0.0f, 0.9f, 0.5f};
  std::vector<float> ma(4), mb(4), va(6), vb(6);
  a.policy_mean(obs, 2, ma);
  b.policy_mean(obs, 2, mb);
  EXPECT_EQ(ma, mb);
  a.values(obs, 2, va);
  b.values(obs, 2, vb);
  EXPECT_EQ(va, vb);
  EXPECT_EQ(a.normaliser().mean(), b.normaliser().mean());
  EXPECT_EQ(a.normaliser().var(), b.normaliser().var());
  EXPECT_EQ(a.normaliser().count(), b.normaliser().count());
  EXPECT_EQ(a.lcf_parameters(), b.lcf_parameters());
  // The RNG continues identically: the same samples after the load.
  std::vector<float> sa(4), sb(4), la(2), lb(2);
  a.act(obs, 2, sa, la);
  b.act(obs, 2, sb, lb);
  EXPECT_EQ(sa, sb);
}

TEST(Checkpoint, RejectsAnotherAlgorithmOrObservationSize) {
  Learner a(copo_def(3, 1));
  const std::string path = temp_path("copo3.pt");
  a.save(path, "");
  LearnerDef ippo = copo_def(3, 1);
  ippo.algorithm = Algorithm::Ippo;
  Learner b(ippo);
  EXPECT_THROW(b.load(path), InputError);
  Learner c(copo_def(4, 1));
  try {
    c.load(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("obs size 3"), std::string::npos) << e.what();
  }
}

TEST(Checkpoint, CorruptTruncatedOrMissingFileIsAnInputError) {
  Learner a(copo_def(3, 1));
  const std::string good = temp_path("good.pt");
  a.save(good, "x");
  const std::string junk = temp_path("junk.pt");
  {
    std::ofstream out(junk, std::ios::binary);
    out << "this is not a checkpoint";
  }
  EXPECT_THROW(a.load(junk), InputError);
  const std::string cut = temp_path("cut.pt");
  {
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream out(cut, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  }
  EXPECT_THROW(a.load(cut), InputError);
  EXPECT_THROW(a.load(temp_path("missing.pt")), InputError);
}

}  // namespace
}  // namespace starling::learn
