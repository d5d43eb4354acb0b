// Learner checkpoints: a round trip restores networks, normaliser, LCF, RNG and the caller's
// state; a checkpoint of another algorithm or observation size, or a corrupt file, is an InputError.
#include "core/errors.hpp"
#include "support/temp_dir.hpp"
#include "learn/learner.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace starling::learn {
namespace {

// A file in this test process's temporary directory (removed when the process exits).
std::string temp_path(const std::string& name) {
  static const testing::TempDir dir("starling_learn_test");
  return dir.file(name);
}

LearnerDef copo_def(int obs_dim, std::uint64_t seed) {
  LearnerDef def;
  def.algorithm = parse_algorithm("copo");
  def.obs_dim = obs_dim;
  def.ppo.hidden = 16;
  def.seed = seed;
  return def;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// An ippo learner's checkpoint as the trainer writes it: the default networks and a trainer-state
// text of the trainer's form.
LearnerDef ippo_def() {
  LearnerDef def;
  def.algorithm = parse_algorithm("ippo");
  def.obs_dim = 91;
  def.seed = 5;
  return def;
}

// Offsets to flip: every byte of the first 128 and the last 160 (first local header, the end of
// the central directory, zip64 and end records, trailer) and 500 more spread evenly over the
// file at an odd stride (record data, padding, local headers, central directory entries).
std::vector<std::size_t> flip_offsets(std::size_t size) {
  std::set<std::size_t> at;
  for (std::size_t k = 0; k < 128 && k < size; ++k) at.insert(k);
  for (std::size_t k = 0; k < 160 && k < size; ++k) at.insert(size - 1 - k);
  const std::size_t stride = (size / 500) | 1;
  for (std::size_t k = 7; k < size; k += stride) at.insert(k);
  return {at.begin(), at.end()};
}

// Expects load(path) to throw InputError naming the file; returns the message.
std::string refused(Learner& l, const std::string& path) {
  try {
    l.load(path);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    return msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return "";
  }
  ADD_FAILURE() << "loaded";
  return "";
}

TEST(Checkpoint, EveryFlippedByteIsRefusedAndTheIntactFileLoads) {
  Learner a(ippo_def());
  const std::string good = temp_path("flip_good.ckpt");
  a.save(good, "starling-trainer-2\niteration 3\n");
  const std::string bytes = bytes_of(good);
  // The trailer, read here independently of the code under test: magic, archive size, FNV-1a 64.
  ASSERT_GT(bytes.size(), 32u);
  EXPECT_EQ(bytes.substr(bytes.size() - 32, 16), "STARLING-CKPT-1\n");
  std::uint64_t size = 0, sum = 0;
  for (int k = 7; k >= 0; --k) size = (size << 8) | static_cast<unsigned char>(bytes[bytes.size() - 16 + static_cast<std::size_t>(k)]);
  for (int k = 7; k >= 0; --k) sum = (sum << 8) | static_cast<unsigned char>(bytes[bytes.size() - 8 + static_cast<std::size_t>(k)]);
  EXPECT_EQ(size, bytes.size() - 32);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t k = 0; k < size; ++k) {
    h ^= static_cast<unsigned char>(bytes[k]);
    h *= 0x100000001b3ULL;
  }
  EXPECT_EQ(sum, h);
  EXPECT_EQ(bytes.compare(0, 4, "PK\x03\x04"), 0) << "the archive is a zip";

  Learner b(ippo_def());
  EXPECT_EQ(b.load(good), "starling-trainer-2\niteration 3\n");
  const std::string bad = temp_path("flip_bad.ckpt");
  const auto offsets = flip_offsets(bytes.size());
  ASSERT_GT(offsets.size(), 700u);
  int loaded = 0;
  Learner c(ippo_def());  // a refused file changes nothing: the checks run before torch reads
  for (std::size_t off : offsets) {
    std::string copy = bytes;
    copy[off] = static_cast<char>(copy[off] ^ 0x10);
    write_bytes(bad, copy);
    try {
      c.load(bad);
      ++loaded;
      ADD_FAILURE() << "flipped byte at offset " << off << " of " << bytes.size() << " loaded";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      if (msg.find(bad) == std::string::npos) ADD_FAILURE() << "offset " << off << ": message lacks the file: " << msg;
    }
    if (loaded > 3) break;
  }
  EXPECT_EQ(loaded, 0);
  // The intact file still loads after all that.
  Learner d(ippo_def());
  EXPECT_EQ(d.load(good), "starling-trainer-2\niteration 3\n");
}

TEST(Checkpoint, TrailerLessArchiveIsCheckedByItsZipCrcs) {
  // A checkpoint written before the trailer existed is the bare archive: it loads when intact, and
  // a flipped byte in any record's data is caught by that record's CRC-32.
  Learner a(ippo_def());
  const std::string sealed = temp_path("legacy_src.ckpt");
  a.save(sealed, "extra");
  std::string archive = bytes_of(sealed);
  archive.resize(archive.size() - 32);
  const std::string legacy = temp_path("legacy.ckpt");
  write_bytes(legacy, archive);
  Learner b(ippo_def());
  EXPECT_EQ(b.load(legacy), "extra");
  // Flip a byte in the middle of the first record's data, at the offset its local header gives.
  ASSERT_EQ(archive.compare(0, 4, "PK\x03\x04"), 0);
  const auto u16 = [&](std::size_t at) {
    return static_cast<std::size_t>(static_cast<unsigned char>(archive[at])) |
           (static_cast<std::size_t>(static_cast<unsigned char>(archive[at + 1])) << 8);
  };
  const std::size_t data = 30 + u16(26) + u16(28);
  std::string flipped = archive;
  flipped[data] = static_cast<char>(flipped[data] ^ 0x01);
  write_bytes(legacy, flipped);
  const std::string msg = refused(b, legacy);
  EXPECT_NE(msg.find("fails its CRC-32"), std::string::npos) << msg;
  // A bare archive cut short has no end-of-central-directory record.
  write_bytes(legacy, archive.substr(0, archive.size() - 10));
  refused(b, legacy);
}

TEST(Checkpoint, FlippedChecksumAndCutTrailerAreNamed) {
  Learner a(ippo_def());
  const std::string good = temp_path("named.ckpt");
  a.save(good, "x");
  const std::string bytes = bytes_of(good);
  const std::string bad = temp_path("named_bad.ckpt");
  std::string copy = bytes;
  copy[bytes.size() / 2] = static_cast<char>(copy[bytes.size() / 2] ^ 0x80);
  write_bytes(bad, copy);
  Learner b(ippo_def());
  std::string msg = refused(b, bad);
  EXPECT_NE(msg.find("FNV-1a checksum does not match"), std::string::npos) << msg;
  write_bytes(bad, bytes + "appended");  // the trailer is no longer last, and neither is the zip's end
  msg = refused(b, bad);
  EXPECT_NE(msg.find("end-of-central-directory"), std::string::npos) << msg;
  write_bytes(bad, "junk" + bytes.substr(4));
  msg = refused(b, bad);
  EXPECT_NE(msg.find("FNV-1a checksum"), std::string::npos) << msg;
  std::string longer = bytes.substr(0, bytes.size() - 32) + "X" + bytes.substr(bytes.size() - 32);
  write_bytes(bad, longer);
  msg = refused(b, bad);
  EXPECT_NE(msg.find("trailer records"), std::string::npos) << msg;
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
  ippo.algorithm = parse_algorithm("ippo");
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
