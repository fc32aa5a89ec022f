#include "persist/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "persist/crc32.hpp"

namespace gnc::persist {
namespace {

constexpr const char* kMagic = "gnc-checkpoint";
constexpr int kFormat = 1;
constexpr std::size_t kMaxHeaderBytes = 512;

bool has_space(const std::string& s) { return s.find_first_of(" \t\r\n") != std::string::npos; }

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path) {
  throw std::runtime_error("checkpoint: " + what + " " + path.string() + ": " + std::strerror(errno));
}

// Closes the descriptor on every path out of save().
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

void write_all(int fd, const std::string& bytes, const std::filesystem::path& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot write", path);
    done += static_cast<std::size_t>(n);
  }
}

void fsync_directory(const std::filesystem::path& dir) {
  Fd d{::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
  if (d.fd < 0) fail("cannot open directory", dir);
  if (::fsync(d.fd) != 0) fail("cannot fsync directory", dir);
}

}  // namespace

CheckpointFile::CheckpointFile(std::filesystem::path directory, std::string name, std::string schema, int version,
                               const CheckpointOptions& options)
    : directory_(std::move(directory)), schema_(std::move(schema)), version_(version), options_(options) {
  if (name.empty() || has_space(name) || name.find('/') != std::string::npos)
    throw std::invalid_argument("checkpoint: file name must be non-empty, without white space or '/'");
  if (schema_.empty() || has_space(schema_)) throw std::invalid_argument("checkpoint: schema must be non-empty, without white space");
  if (version_ < 1) throw std::invalid_argument("checkpoint: schema version must be >= 1");
  if (options_.fsync == FsyncPolicy::kInterval && (!std::isfinite(options_.fsync_interval_s) || !(options_.fsync_interval_s > 0.0)))
    throw std::invalid_argument("checkpoint: fsync interval must be positive");
  path_ = directory_ / name;
  tmp_path_ = directory_ / (name + ".tmp");
}

bool CheckpointFile::fsync_due(Clock::time_point now) const {
  switch (options_.fsync) {
    case FsyncPolicy::kAlways: return true;
    case FsyncPolicy::kNever: return false;
    case FsyncPolicy::kInterval:
      return !last_fsync_ || std::chrono::duration<double>(now - *last_fsync_).count() >= options_.fsync_interval_s;
  }
  return true;
}

void CheckpointFile::save(const nlohmann::json& state, Clock::time_point now) {
  std::string payload;
  try {
    if (options_.encoding == PayloadEncoding::kCbor) {
      const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(state);
      payload.assign(bytes.begin(), bytes.end());
    } else {
      payload = state.dump();
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("checkpoint: state cannot be serialised: ") + e.what());
  }
  char crc[16];
  std::snprintf(crc, sizeof crc, "%08x", crc32(payload));
  std::ostringstream header;
  header << kMagic << ' ' << kFormat << ' ' << (options_.encoding == PayloadEncoding::kCbor ? "cbor" : "json") << ' ' << schema_ << ' ' << version_ << ' ' << payload.size() << ' ' << crc << '\n';

  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw std::runtime_error("checkpoint: cannot create directory " + directory_.string() + ": " + ec.message());
  const bool durable = fsync_due(now);
  {
    Fd f{::open(tmp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)};
    if (f.fd < 0) fail("cannot create", tmp_path_);
    write_all(f.fd, header.str() + payload, tmp_path_);
    if (durable && ::fsync(f.fd) != 0) fail("cannot fsync", tmp_path_);
    const int fd = f.fd;
    f.fd = -1;
    if (::close(fd) != 0) fail("cannot close", tmp_path_);
  }
  if (::rename(tmp_path_.c_str(), path_.c_str()) != 0) fail("cannot rename over", path_);
  if (durable) {
    fsync_directory(directory_);
    last_fsync_ = now;
    ++fsyncs_;
  }
  ++saves_;
}

std::optional<nlohmann::json> CheckpointFile::load() {
  const auto refuse = [this](LoadStatus status, std::string reason) -> std::optional<nlohmann::json> {
    last_status_ = status;
    last_reason_ = path_.string() + ": " + std::move(reason);
    return std::nullopt;
  };
  std::ifstream in(path_, std::ios::binary);
  if (!in) {
    if (!std::filesystem::exists(path_)) return refuse(LoadStatus::kMissing, "no checkpoint");
    return refuse(LoadStatus::kCorrupt, std::string("cannot be read: ") + std::strerror(errno));
  }
  std::string header;
  char c;
  while (header.size() < kMaxHeaderBytes && in.get(c) && c != '\n') header.push_back(c);
  if (!in || c != '\n') return refuse(LoadStatus::kCorrupt, "no complete header line");
  std::istringstream h(header);
  std::string magic, encoding, schema, crc_hex, extra;
  int format = 0, version = 0;
  std::size_t bytes = 0;
  if (!(h >> magic >> format) || magic != kMagic) return refuse(LoadStatus::kCorrupt, "malformed header '" + header + "'");
  if (format != kFormat)
    return refuse(LoadStatus::kIncompatible, "checkpoint format " + std::to_string(format) + ", expected " + std::to_string(kFormat));
  if (!(h >> encoding >> schema >> version >> bytes >> crc_hex) || (h >> extra) || (encoding != "json" && encoding != "cbor"))
    return refuse(LoadStatus::kCorrupt, "malformed header '" + header + "'");
  if (schema != schema_ || version != version_)
    return refuse(LoadStatus::kIncompatible, "schema " + schema + " version " + std::to_string(version) + ", expected " +
                                                 schema_ + " version " + std::to_string(version_));
  std::string payload((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (payload.size() != bytes)
    return refuse(LoadStatus::kCorrupt, "payload of " + std::to_string(payload.size()) + " bytes, header says " +
                                            std::to_string(bytes) + " (torn write)");
  char crc[16];
  std::snprintf(crc, sizeof crc, "%08x", crc32(payload));
  if (crc_hex != crc) return refuse(LoadStatus::kCorrupt, "CRC " + std::string(crc) + ", header says " + crc_hex);
  try {
    nlohmann::json state = encoding == "cbor" ? nlohmann::json::from_cbor(payload) : nlohmann::json::parse(payload);
    last_status_ = LoadStatus::kLoaded;
    last_reason_.clear();
    return state;
  } catch (const nlohmann::json::exception& e) {
    return refuse(LoadStatus::kCorrupt, "payload is not " + encoding + ": " + e.what());
  }
}

void CheckpointFile::remove() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
  std::filesystem::remove(tmp_path_, ec);
}

}  // namespace gnc::persist
