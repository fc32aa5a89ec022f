// Atomic checkpoint files: exact round trip, torn writes never yield a state, refusals carry a reason.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <limits>

#include "persist/checkpoint_file.hpp"
#include "persist/crc32.hpp"
#include "scratch_dir.hpp"

using namespace gnc::persist;
using nlohmann::json;

namespace {

json sample_state() {
  // Doubles chosen to need all 17 significant digits, or to be extreme (subnormal, signed zero, huge).
  return {{"t_s", 1234.5000000000002},
          {"third", 1.0 / 3.0},
          {"q", {0.7071067811865476, -0.0, 1e-300, 5e-324}},
          {"max", std::numeric_limits<double>::max()},
          {"mode", "SAFE_HOLD"},
          {"count", 18446744073709551615ull},
          {"nested", {{"ids", {"a", "b"}}, {"flag", true}}}};
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_all(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

}  // namespace

TEST(Crc32, MatchesTheStandardCheckValue) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);  // the CRC-32/ISO-HDLC check value
  EXPECT_EQ(crc32(""), 0u);
}

TEST(CheckpointFile, RoundTripIsExactInAFreshInstance) {
  test::ScratchDir dir;
  const json state = sample_state();
  CheckpointFile(dir.path, "sim.ckpt", "gnc-test", 3).save(state);
  CheckpointFile reader(dir.path, "sim.ckpt", "gnc-test", 3);
  const auto loaded = reader.load();
  ASSERT_TRUE(loaded) << reader.last_reason();
  EXPECT_EQ(reader.last_status(), LoadStatus::kLoaded);
  EXPECT_TRUE(reader.last_reason().empty());
  EXPECT_EQ(*loaded, state);
  // Bit for bit, including the sign of zero and the subnormal.
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(loaded->at("q")[i].get<double>()),
              std::bit_cast<std::uint64_t>(state.at("q")[i].get<double>())) << i;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(loaded->at("t_s").get<double>()), std::bit_cast<std::uint64_t>(1234.5000000000002));
  EXPECT_FALSE(std::filesystem::exists(dir.path / "sim.ckpt.tmp"));
}

TEST(CheckpointFile, CborPayloadRoundTripsExactlyAndIsReadWhateverTheReadersOption) {
  test::ScratchDir dir;
  const json state = sample_state();
  CheckpointFile(dir.path, "sim.ckpt", "gnc-test", 1, {FsyncPolicy::kNever, 1.0, PayloadEncoding::kCbor}).save(state);
  const std::string bytes = read_all(dir.path / "sim.ckpt");
  EXPECT_EQ(bytes.rfind("gnc-checkpoint 1 cbor gnc-test 1 ", 0), 0u) << bytes.substr(0, 40);
  CheckpointFile reader(dir.path, "sim.ckpt", "gnc-test", 1);  // JSON-text writer options
  const auto loaded = reader.load();
  ASSERT_TRUE(loaded) << reader.last_reason();
  EXPECT_EQ(*loaded, state);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(loaded->at("q")[3].get<double>()), std::bit_cast<std::uint64_t>(5e-324));
  // Torn CBOR is refused like torn text.
  write_all(dir.path / "sim.ckpt", bytes.substr(0, bytes.size() - 3));
  EXPECT_FALSE(reader.load());
  EXPECT_EQ(reader.last_status(), LoadStatus::kCorrupt);
}

TEST(CheckpointFile, MissingFileIsNothingWithAReason) {
  test::ScratchDir dir;
  CheckpointFile f(dir.path / "not-yet", "sim.ckpt", "gnc-test", 1);
  EXPECT_FALSE(f.load());
  EXPECT_EQ(f.last_status(), LoadStatus::kMissing);
  EXPECT_NE(f.last_reason().find("no checkpoint"), std::string::npos);
  f.save(json{{"a", 1}});  // creates the directory
  EXPECT_EQ(f.load(), (json{{"a", 1}}));
  f.remove();
  EXPECT_FALSE(f.load());
  EXPECT_EQ(f.last_status(), LoadStatus::kMissing);
}

TEST(CheckpointFile, LaterSaveReplacesTheEarlier) {
  test::ScratchDir dir;
  CheckpointFile f(dir.path, "sim.ckpt", "gnc-test", 1);
  f.save(json{{"tick", 1}});
  f.save(json{{"tick", 2}});
  EXPECT_EQ(f.load(), (json{{"tick", 2}}));
  EXPECT_EQ(f.saves(), 2u);
}

TEST(CheckpointFile, StrayTmpFromATornSaveIsIgnored) {
  test::ScratchDir dir;
  CheckpointFile f(dir.path, "sim.ckpt", "gnc-test", 1);
  write_all(dir.path / "sim.ckpt.tmp", "gnc-checkpoint 1 json gnc-test 1 999 0000");  // crash before the rename
  EXPECT_FALSE(f.load());
  EXPECT_EQ(f.last_status(), LoadStatus::kMissing);
  f.save(json{{"tick", 7}});
  write_all(dir.path / "sim.ckpt.tmp", "{\"tick\": 8");  // the next save torn mid-write
  EXPECT_EQ(f.load(), (json{{"tick", 7}}));
  f.save(json{{"tick", 9}});  // and a later save overwrites the stray file
  EXPECT_EQ(f.load(), (json{{"tick", 9}}));
}

TEST(CheckpointFile, EveryTruncationOfTheMainFileIsRefusedNeverACrash) {
  test::ScratchDir dir;
  CheckpointFile f(dir.path, "sim.ckpt", "gnc-test", 1);
  // A payload whose prefixes are themselves valid JSON ("1", "12", ...): only the length check catches those.
  for (const json& state : {sample_state(), json(1234567890123456789ll)}) {
    f.save(state);
    const std::string full = read_all(f.path());
    for (std::size_t n = 0; n < full.size(); ++n) {
      write_all(f.path(), full.substr(0, n));
      EXPECT_FALSE(f.load()) << "truncated to " << n << " of " << full.size();
      EXPECT_EQ(f.last_status(), LoadStatus::kCorrupt) << n;
      EXPECT_FALSE(f.last_reason().empty()) << n;
    }
    write_all(f.path(), full);
    EXPECT_EQ(f.load(), state);
  }
}

TEST(CheckpointFile, FlippedPayloadBitIsRefusedByTheCrc) {
  test::ScratchDir dir;
  CheckpointFile f(dir.path, "sim.ckpt", "gnc-test", 1);
  f.save(json{{"propellant_used_kg", 7.15}});
  std::string bytes = read_all(f.path());
  const auto at = bytes.find("7.15");
  ASSERT_NE(at, std::string::npos);
  bytes[at] = '8';  // still valid JSON of the same length: only the CRC can tell
  write_all(f.path(), bytes);
  EXPECT_FALSE(f.load());
  EXPECT_EQ(f.last_status(), LoadStatus::kCorrupt);
  EXPECT_NE(f.last_reason().find("CRC"), std::string::npos) << f.last_reason();
  write_all(f.path(), "not a checkpoint at all\n{}");
  EXPECT_FALSE(f.load());
  EXPECT_NE(f.last_reason().find("malformed header"), std::string::npos) << f.last_reason();
  write_all(f.path(), "gnc-checkpoint 1 xml gnc-test 1 2 00000000\n{}");
  EXPECT_FALSE(f.load());
  EXPECT_NE(f.last_reason().find("malformed header"), std::string::npos) << f.last_reason();
  write_all(f.path(), "gnc-checkpoint 2 json gnc-test 1 2 00000000\n{}");
  EXPECT_FALSE(f.load());
  EXPECT_EQ(f.last_status(), LoadStatus::kIncompatible);
}

TEST(CheckpointFile, OtherSchemaOrVersionIsRefusedWithAReason) {
  test::ScratchDir dir;
  CheckpointFile(dir.path, "sim.ckpt", "gnc-actuator-sim", 1).save(json{{"a", 1}});
  CheckpointFile v2(dir.path, "sim.ckpt", "gnc-actuator-sim", 2);
  EXPECT_FALSE(v2.load());
  EXPECT_EQ(v2.last_status(), LoadStatus::kIncompatible);
  EXPECT_NE(v2.last_reason().find("schema gnc-actuator-sim version 1, expected gnc-actuator-sim version 2"), std::string::npos)
      << v2.last_reason();
  CheckpointFile other(dir.path, "sim.ckpt", "gnc-planner", 1);
  EXPECT_FALSE(other.load());
  EXPECT_EQ(other.last_status(), LoadStatus::kIncompatible);
}

TEST(CheckpointFile, FailedSaveThrowsAndLeavesThePreviousCheckpoint) {
  test::ScratchDir dir;
  CheckpointFile f(dir.path, "sim.ckpt", "gnc-test", 1);
  f.save(json{{"tick", 1}});
  std::filesystem::create_directory(dir.path / "sim.ckpt.tmp");  // the temporary file cannot be created
  EXPECT_THROW(f.save(json{{"tick", 2}}), std::runtime_error);
  EXPECT_EQ(f.load(), (json{{"tick", 1}}));
  EXPECT_THROW(f.save(json(std::string("\xff\xfe"))), std::invalid_argument);  // not UTF-8: not serialisable
}

TEST(CheckpointFile, FsyncPolicyDecidesWhichSavesAreDurable) {
  test::ScratchDir dir;
  using std::chrono::milliseconds;
  const CheckpointFile::Clock::time_point t0{};
  CheckpointFile always(dir.path, "a", "gnc-test", 1, {FsyncPolicy::kAlways});
  CheckpointFile never(dir.path, "n", "gnc-test", 1, {FsyncPolicy::kNever});
  CheckpointFile every(dir.path, "e", "gnc-test", 1, {FsyncPolicy::kInterval, 1.0});
  for (int ms : {0, 500, 1000, 1200, 2500}) {
    always.save(json(ms), t0 + milliseconds(ms));
    never.save(json(ms), t0 + milliseconds(ms));
    every.save(json(ms), t0 + milliseconds(ms));
  }
  EXPECT_EQ(always.fsyncs(), 5u);
  EXPECT_EQ(never.fsyncs(), 0u);
  EXPECT_EQ(every.fsyncs(), 3u);  // at 0, 1.0 (1 s after 0) and 2.5 s (1.5 s after 1.0)
  EXPECT_EQ(every.load(), json(2500));  // every save is on disk whether or not it was made durable
}

TEST(CheckpointFile, BadConstructionIsRefused) {
  test::ScratchDir dir;
  EXPECT_THROW(CheckpointFile(dir.path, "", "s", 1), std::invalid_argument);
  EXPECT_THROW(CheckpointFile(dir.path, "a b", "s", 1), std::invalid_argument);
  EXPECT_THROW(CheckpointFile(dir.path, "a/b", "s", 1), std::invalid_argument);
  EXPECT_THROW(CheckpointFile(dir.path, "a", "my schema", 1), std::invalid_argument);
  EXPECT_THROW(CheckpointFile(dir.path, "a", "s", 0), std::invalid_argument);
  EXPECT_THROW(CheckpointFile(dir.path, "a", "s", 1, {FsyncPolicy::kInterval, 0.0}), std::invalid_argument);
}
