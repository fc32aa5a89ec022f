#pragma once
// A checkpoint cheap enough to save at control rate: two slots in one pre-allocated file, written in place with
// one pwrite each, alternately. A save never touches the slot holding the newest good state, so a crash at any
// instant (even mid-write) leaves that one intact; load() takes the valid slot (magic, schema, length, CRC-32)
// with the highest sequence number. No rename, no new blocks: CheckpointFile's write-and-rename costs ~1 ms wall
// per save on ext4 (the rename over an existing file forces the new data out), which at 1 000+ ticks/s is the
// whole tick budget; this costs a few microseconds plus the JSON dump.
// Durability: process crashes need nothing (the page cache survives them); fdatasync at most every
// `fsync_interval_s` bounds what a host crash loses.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace gnc::persist {

class SlotFile {
 public:
  using Clock = std::chrono::steady_clock;
  // Throws std::invalid_argument for an empty name or schema; std::runtime_error when the file cannot be opened.
  SlotFile(const std::filesystem::path& directory, const std::string& name, std::string schema, double fsync_interval_s = 1.0);
  ~SlotFile();
  SlotFile(const SlotFile&) = delete;
  SlotFile& operator=(const SlotFile&) = delete;

  // Throws std::runtime_error (with errno text) when the write fails; the other slot is intact then.
  void save(const nlohmann::json& state) { save_text(state.dump()); }
  // The same for a state already dumped as JSON text (callers that assemble it from cached parts); load()
  // parses it and refuses text that is not JSON.
  void save_text(std::string_view json_text);
  // The newest valid state, or nothing (missing, or both slots invalid: last_reason() says why).
  std::optional<nlohmann::json> load();
  const std::string& last_reason() const { return last_reason_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::string schema_;
  double fsync_interval_s_;
  int fd_ = -1;
  std::uint64_t capacity_ = 0;  // bytes per slot
  std::uint64_t seq_ = 0;       // of the newest slot written or loaded
  int next_slot_ = 0;
  Clock::time_point last_sync_{};
  std::string last_reason_;
};

}  // namespace gnc::persist
