// SlotFile: the control-rate checkpoint. A crash can leave at most the slot being written torn; the other slot,
// holding the previous save, must then be what load() returns.
#include "persist/slot_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"

namespace gnc::persist {
namespace {

using test::ScratchDir;

nlohmann::json state_of(int k) { return {{"tick", k}, {"q", {1.0, 0.0, 1e-17 * k, -0.1 * k}}, {"label", std::string(static_cast<std::size_t>(k % 7), 'x')}}; }

TEST(SlotFile, MissingFileLoadsNothingWithoutReason) {
  ScratchDir dir;
  SlotFile f(dir.path, "a.checkpoint", "svc/1");
  EXPECT_FALSE(f.load());
  EXPECT_TRUE(f.last_reason().empty());
}

TEST(SlotFile, ReopenedFileGivesTheNewestSaveExactly) {
  ScratchDir dir;
  {
    SlotFile f(dir.path, "a.checkpoint", "svc/1");
    for (int k = 1; k <= 25; ++k) f.save(state_of(k));
  }
  SlotFile g(dir.path, "a.checkpoint", "svc/1");
  const auto loaded = g.load();
  ASSERT_TRUE(loaded);
  EXPECT_EQ(*loaded, state_of(25));  // doubles compare exactly: the JSON text round-trips them
  // Saving after a reload continues the sequence: the next reopen sees the newer state, not a stale slot.
  g.save(state_of(26));
  SlotFile h(dir.path, "a.checkpoint", "svc/1");
  EXPECT_EQ(*h.load(), state_of(26));
}

TEST(SlotFile, TornNewestSlotFallsBackToThePreviousSave) {
  ScratchDir dir;
  {
    SlotFile f(dir.path, "a.checkpoint", "svc/1");
    f.save(state_of(1));  // slot 0
    f.save(state_of(2));  // slot 1
  }
  // Corrupt one payload byte of slot 1 (the newest): a write cut short by a power loss looks like this.
  const auto path = dir.path / "a.checkpoint";
  const auto size = std::filesystem::file_size(path);
  const int fd = ::open(path.c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  const char junk = '#';
  ASSERT_EQ(::pwrite(fd, &junk, 1, static_cast<off_t>(size / 2 + 40)), 1);
  ::close(fd);
  SlotFile g(dir.path, "a.checkpoint", "svc/1");
  const auto loaded = g.load();
  ASSERT_TRUE(loaded);
  EXPECT_EQ(*loaded, state_of(1));
}

TEST(SlotFile, OtherSchemaIsRefusedWithAReason) {
  ScratchDir dir;
  {
    SlotFile f(dir.path, "a.checkpoint", "svc/1");
    f.save(state_of(3));
  }
  SlotFile g(dir.path, "a.checkpoint", "svc/2");
  EXPECT_FALSE(g.load());
  EXPECT_NE(g.last_reason().find("schema 'svc/1'"), std::string::npos) << g.last_reason();
}

TEST(SlotFile, GrowingKeepsAValidStateAndTheNewOne) {
  ScratchDir dir;
  SlotFile f(dir.path, "a.checkpoint", "svc/1");
  f.save(state_of(1));
  nlohmann::json big = {{"blob", std::string(300 * 1024, 'b')}};  // beyond the 64-KiB first slot size
  f.save(big);
  SlotFile g(dir.path, "a.checkpoint", "svc/1");
  EXPECT_EQ(*g.load(), big);
  f.save(state_of(4));
  SlotFile h(dir.path, "a.checkpoint", "svc/1");
  EXPECT_EQ(*h.load(), state_of(4));
}

}  // namespace
}  // namespace gnc::persist
