#pragma once
// One service's checkpoint: a JSON state saved atomically so a crash at any instant leaves either the previous
// or the new state on disk, never a mix.
//
// save(): write DIR/NAME.tmp, fsync it (per policy), rename it over DIR/NAME, fsync DIR (per policy). rename()
// is atomic on POSIX file systems; without the fsyncs a power loss may still leave an empty or partial file
// (the kernel may reorder the data and the rename), which load() detects by the header's length and CRC.
// Process crashes (the fault model of the service graph) need no fsync at all: the page cache survives them.
//
// File format: one header line, then the payload (the state's compact JSON text, or its CBOR encoding: about
// two thirds of the size for number-heavy states, and faster to write):
//   gnc-checkpoint 1 <json|cbor> <schema> <version> <payload bytes> <crc32 hex>\n<payload>
// load() refuses a file of another schema or version, a short or over-long payload and a CRC mismatch, with a
// reason; it never throws for file contents.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace gnc::persist {

enum class FsyncPolicy {
  kAlways,    // every save survives a power loss (two fsyncs per save)
  kNever,     // survives process crashes only
  kInterval,  // fsync at most every fsync_interval_s; saves in between survive process crashes only
};

enum class PayloadEncoding { kJsonText, kCbor };

struct CheckpointOptions {
  FsyncPolicy fsync = FsyncPolicy::kAlways;
  double fsync_interval_s = 1.0;  // for kInterval
  PayloadEncoding encoding = PayloadEncoding::kJsonText;  // what save() writes; load() reads either
};

enum class LoadStatus { kLoaded, kMissing, kCorrupt, kIncompatible };

class CheckpointFile {
 public:
  using Clock = std::chrono::steady_clock;

  // `schema`: a name without white space (e.g. "gnc-actuator-sim"); `version` >= 1. Creates nothing yet.
  // Throws std::invalid_argument for an empty or white-space name or schema, a version < 1, or a
  // non-positive or non-finite fsync interval.
  CheckpointFile(std::filesystem::path directory, std::string name, std::string schema, int version,
                 const CheckpointOptions& options = {});

  // Atomically replaces the checkpoint; creates the directory if needed. Throws std::runtime_error (naming the
  // path and errno text) when a write, fsync or rename fails; the previous checkpoint is intact then.
  void save(const nlohmann::json& state) { save(state, Clock::now()); }
  void save(const nlohmann::json& state, Clock::time_point now);  // `now` decides kInterval fsyncs

  // The saved state, or nothing: missing file, or one that is corrupt or of another schema/version (see
  // last_status() and last_reason()). A stray NAME.tmp from a torn save is ignored.
  std::optional<nlohmann::json> load();

  // Deletes the checkpoint (e.g. after a clean end); a missing file is not an error.
  void remove();

  LoadStatus last_status() const { return last_status_; }
  const std::string& last_reason() const { return last_reason_; }  // empty after a successful load
  const std::filesystem::path& path() const { return path_; }
  std::uint64_t saves() const { return saves_; }
  std::uint64_t fsyncs() const { return fsyncs_; }  // saves that were made durable

 private:
  bool fsync_due(Clock::time_point now) const;

  std::filesystem::path directory_, path_, tmp_path_;
  std::string schema_;
  int version_;
  CheckpointOptions options_;
  std::optional<Clock::time_point> last_fsync_;
  LoadStatus last_status_ = LoadStatus::kMissing;
  std::string last_reason_;
  std::uint64_t saves_ = 0, fsyncs_ = 0;
};

}  // namespace gnc::persist
