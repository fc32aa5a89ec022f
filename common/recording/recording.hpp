#pragma once
// A recording of the bus (docs/recording.md): every sample of every topic as its CDR bytes, with its topic and
// type, the writer that sent it (GUID, authenticated participant, per-writer sequence number), its sim time and
// tick and the wall time it was received, in one SQLite file (schema version 1). File I/O only, no DDS: the offline
// tools read a recording without a participant.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace gnc::recording {

inline constexpr int kSchemaVersion = 1;
inline constexpr const char* kFormatName = "iss-gnc-recording";

// A file that is not a recording, a schema this build does not know, or a failed SQLite call: what and where.
struct RecordingError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Message {
  std::string topic;               // topic name, e.g. "attitude/state"
  std::string type;                // IDL type, e.g. "gnc::AttitudeState"
  std::string writer_guid;         // the writer's 16-byte GUID in hex
  std::string writer_participant;  // the participant it authenticated as ("" when unknown: an insecure bus)
  std::uint64_t writer_sequence = 0;  // the writer's sequence number of this sample (1, 2, ... per writer)
  double sim_time_s = 0.0;         // header.stamp.t_s of the sample
  std::uint64_t tick = 0;          // header.stamp.tick
  std::int64_t receive_time_ns = 0;  // wall clock (CLOCK_REALTIME) when the recorder received it
  std::vector<std::uint8_t> data;  // the sample as the bus carries it: encapsulation header, then CDR
};

struct TopicSummary {
  std::string name;
  std::string type;
  std::uint64_t messages = 0;
  double first_sim_time_s = 0.0, last_sim_time_s = 0.0;
};

// Holds an SQLite connection; closes it on destruction.
class Database {
 public:
  Database(const std::string& path, bool read_only, bool create);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  sqlite3* handle() { return db_; }
  void exec(const std::string& sql);
  const std::string& path() const { return path_; }

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

enum class OpenMode {
  kCreate,  // a new file; an existing one is refused (a recording is never overwritten)
  kAppend,  // add to an existing recording of this schema, or start one
};

class Writer {
 public:
  // Throws RecordingError (an existing file with kCreate, a file that is not a recording with kAppend, ...).
  Writer(const std::string& path, OpenMode mode);
  ~Writer();  // commits what was added
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  void set_metadata(const std::string& key, const std::string& value);
  std::map<std::string, std::string> metadata();
  // Adds to the open transaction; durable once commit() returns (WAL: survives a crash of this process).
  void add(const Message& m);
  void commit();
  std::uint64_t added() const { return added_; }
  // The highest sequence number stored for each writer GUID (what an appending recorder continues from).
  std::map<std::string, std::uint64_t> last_sequences();

 private:
  std::int64_t topic_id(const std::string& name, const std::string& type);
  std::int64_t writer_id(const std::string& guid, const std::string& participant);
  void begin();

  Database db_;
  sqlite3_stmt* insert_message_ = nullptr;
  std::map<std::string, std::int64_t> topic_ids_;
  std::map<std::string, std::pair<std::int64_t, std::string>> writers_;  // guid -> (id, participant)
  bool in_transaction_ = false;
  std::uint64_t added_ = 0;
};

class Reader {
 public:
  // Read-only. Throws RecordingError for a missing file, a file that is not a recording or another schema.
  explicit Reader(const std::string& path);
  std::map<std::string, std::string> metadata();
  std::vector<TopicSummary> topics();
  // Every message of `topic` (every topic when empty) in the order received.
  void for_each(const std::string& topic, const std::function<void(const Message&)>& visit);

 private:
  Database db_;
};

}  // namespace gnc::recording
