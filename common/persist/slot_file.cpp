#include "persist/slot_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "persist/crc32.hpp"

namespace gnc::persist {
namespace {

constexpr char kMagic[8] = {'g', 'n', 'c', 's', 'l', 'o', 't', '1'};
constexpr std::uint64_t kMinCapacity = 64 * 1024;

// Slot layout: magic[8] | seq u64 | payload length u64 | crc32 u32 | schema length u32 | schema | payload.
struct Header {
  char magic[8];
  std::uint64_t seq;
  std::uint64_t length;
  std::uint32_t crc;
  std::uint32_t schema_length;
};

std::runtime_error io_error(const std::string& what, const std::filesystem::path& path) {
  return std::runtime_error(what + " " + path.string() + ": " + std::strerror(errno));
}

}  // namespace

SlotFile::SlotFile(const std::filesystem::path& directory, const std::string& name, std::string schema, double fsync_interval_s)
    : path_(directory / name), schema_(std::move(schema)), fsync_interval_s_(fsync_interval_s) {
  if (name.empty() || schema_.empty()) throw std::invalid_argument("slot file: empty name or schema");
  std::filesystem::create_directories(directory);
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd_ < 0) throw io_error("cannot open", path_);
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && st.st_size > 0) capacity_ = static_cast<std::uint64_t>(st.st_size) / 2;
}

SlotFile::~SlotFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<nlohmann::json> SlotFile::load() {
  last_reason_.clear();
  if (capacity_ == 0) return std::nullopt;
  std::optional<nlohmann::json> best;
  std::uint64_t best_seq = 0;
  std::string reasons;
  for (int slot = 0; slot < 2; ++slot) {
    std::vector<char> buf(capacity_);
    const auto n = ::pread(fd_, buf.data(), buf.size(), static_cast<off_t>(slot * capacity_));
    Header h{};
    if (n < static_cast<ssize_t>(sizeof h)) { reasons += " slot " + std::to_string(slot) + " short;"; continue; }
    std::memcpy(&h, buf.data(), sizeof h);
    if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) { reasons += " slot " + std::to_string(slot) + " empty;"; continue; }
    const std::uint64_t end = sizeof h + h.schema_length + h.length;
    if (end > static_cast<std::uint64_t>(n)) { reasons += " slot " + std::to_string(slot) + " truncated;"; continue; }
    const std::string schema(buf.data() + sizeof h, h.schema_length);
    const std::string payload(buf.data() + sizeof h + h.schema_length, h.length);
    if (schema != schema_) { reasons += " slot " + std::to_string(slot) + " of schema '" + schema + "';"; continue; }
    if (crc32(payload) != h.crc) { reasons += " slot " + std::to_string(slot) + " CRC mismatch (torn write);"; continue; }
    if (best && h.seq <= best_seq) continue;
    try {
      best = nlohmann::json::parse(payload);
      best_seq = h.seq;
      next_slot_ = 1 - slot;
    } catch (const nlohmann::json::exception&) {
      reasons += " slot " + std::to_string(slot) + " not JSON;";
    }
  }
  if (best) seq_ = best_seq;
  else last_reason_ = path_.string() + ":" + reasons;
  return best;
}

void SlotFile::save_text(std::string_view payload) {
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.seq = seq_ + 1;
  h.length = payload.size();
  h.crc = crc32(payload);
  h.schema_length = static_cast<std::uint32_t>(schema_.size());
  const std::uint64_t need = sizeof h + schema_.size() + payload.size();
  if (need > capacity_) {
    // Grow: copy the newest good slot to the new slot 1 (beyond both old slots) first, then write slot 0, so the
    // file holds a valid state throughout.
    std::uint64_t capacity = std::max(kMinCapacity, capacity_);
    while (capacity < need) capacity *= 2;
    if (capacity_ > 0) {
      const int newest = 1 - next_slot_;
      std::vector<char> keep(capacity_);
      if (::pread(fd_, keep.data(), keep.size(), static_cast<off_t>(newest * capacity_)) < 0) throw io_error("cannot read", path_);
      if (::pwrite(fd_, keep.data(), keep.size(), static_cast<off_t>(capacity)) < 0) throw io_error("cannot write", path_);
    }
    if (::ftruncate(fd_, static_cast<off_t>(2 * capacity)) != 0) throw io_error("cannot grow", path_);
    capacity_ = capacity;
    next_slot_ = 0;
  }
  // One pwritev: no copy of the payload into a record buffer.
  iovec parts[3] = {{&h, sizeof h}, {const_cast<char*>(schema_.data()), schema_.size()},
                    {const_cast<char*>(payload.data()), payload.size()}};
  const auto written = ::pwritev(fd_, parts, 3, static_cast<off_t>(next_slot_ * capacity_));
  if (written != static_cast<ssize_t>(need)) throw io_error("cannot write", path_);
  seq_ = h.seq;
  next_slot_ = 1 - next_slot_;
  const auto now = Clock::now();
  if (std::chrono::duration<double>(now - last_sync_).count() >= fsync_interval_s_) {
    ::fdatasync(fd_);
    last_sync_ = now;
  }
}

}  // namespace gnc::persist
