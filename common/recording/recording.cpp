#include "recording/recording.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include <sqlite3.h>

namespace gnc::recording {
namespace {

[[noreturn]] void fail(sqlite3* db, const std::string& path, const std::string& what) {
  throw RecordingError(path + ": " + what + (db ? std::string(": ") + sqlite3_errmsg(db) : std::string()));
}

// One prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(Database& db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db.handle(), sql, -1, &stmt_, nullptr) != SQLITE_OK) fail(db.handle(), db.path(), sql);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() { return stmt_; }
  void text(int i, const std::string& v) { sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT); }
  void integer(int i, std::int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
  bool row() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail(db_.handle(), db_.path(), "query failed");
    return false;
  }
  std::string column_text(int i) {
    const auto* p = sqlite3_column_text(stmt_, i);
    return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i))) : std::string();
  }
  std::int64_t column_int(int i) { return sqlite3_column_int64(stmt_, i); }
  double column_double(int i) { return sqlite3_column_double(stmt_, i); }

 private:
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

constexpr const char* kSchema = R"sql(
CREATE TABLE metadata (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE topics (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, type TEXT NOT NULL);
CREATE TABLE writers (id INTEGER PRIMARY KEY, guid TEXT NOT NULL UNIQUE, participant TEXT NOT NULL);
CREATE TABLE messages (
  id INTEGER PRIMARY KEY,
  topic_id INTEGER NOT NULL REFERENCES topics(id),
  writer_id INTEGER NOT NULL REFERENCES writers(id),
  writer_sequence INTEGER NOT NULL,
  sim_time_s REAL,
  tick INTEGER NOT NULL,
  receive_time_ns INTEGER NOT NULL,
  data BLOB NOT NULL);
CREATE INDEX messages_by_topic ON messages(topic_id, id);
)sql";

// Whether the database has no tables at all; throws for a file that is not an SQLite database.
bool is_empty(Database& db) {
  try {
    Statement q(db, "SELECT count(*) FROM sqlite_master");
    return q.row() && q.column_int(0) == 0;
  } catch (const RecordingError&) {
    throw RecordingError(db.path() + ": not an iss-gnc recording (not an SQLite database)");
  }
}

// Throws unless `db` holds a recording of this schema.
void check_schema(Database& db) {
  is_empty(db);
  Statement has(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name IN ('metadata', 'topics', 'writers', 'messages')");
  if (!has.row() || has.column_int(0) != 4) throw RecordingError(db.path() + ": not an iss-gnc recording (no recording tables)");
  Statement q(db, "SELECT key, value FROM metadata WHERE key IN ('format', 'schema_version')");
  std::map<std::string, std::string> m;
  while (q.row()) m[q.column_text(0)] = q.column_text(1);
  if (m["format"] != kFormatName) throw RecordingError(db.path() + ": not an iss-gnc recording (format '" + m["format"] + "')");
  if (m["schema_version"] != std::to_string(kSchemaVersion))
    throw RecordingError(db.path() + ": recording schema version " + m["schema_version"] + ", this build reads " +
                         std::to_string(kSchemaVersion));
}

}  // namespace

Database::Database(const std::string& path, bool read_only, bool create) : path_(path) {
  const int flags = read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0));
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordingError(path + ": cannot open: " + why);
  }
  sqlite3_busy_timeout(db_, 5000);
}

Database::~Database() { sqlite3_close(db_); }

void Database::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "error";
    sqlite3_free(err);
    throw RecordingError(path_ + ": " + why + " (in: " + sql.substr(0, 60) + ")");
  }
}

Writer::Writer(const std::string& path, OpenMode mode)
    : db_(path, false, mode == OpenMode::kCreate || !std::filesystem::exists(path)) {
  const bool fresh = is_empty(db_);
  if (!fresh && mode == OpenMode::kCreate) throw RecordingError(path + ": exists (a recording is never overwritten; append to it or choose a new file)");
  // WAL with synchronous NORMAL: a committed transaction survives a crash of this process (not a power loss),
  // and a commit costs no fsync of the database file.
  db_.exec("PRAGMA journal_mode = WAL");
  db_.exec("PRAGMA synchronous = NORMAL");
  if (fresh) {
    db_.exec(std::string("BEGIN;") + kSchema + "INSERT INTO metadata VALUES ('format', '" + kFormatName +
             "'), ('schema_version', '" + std::to_string(kSchemaVersion) + "'); COMMIT;");
  }
  check_schema(db_);
  {
    Statement q(db_, "SELECT id, name FROM topics");
    while (q.row()) topic_ids_[q.column_text(1)] = q.column_int(0);
  }
  {
    Statement q(db_, "SELECT id, guid, participant FROM writers");
    while (q.row()) writers_[q.column_text(1)] = {q.column_int(0), q.column_text(2)};
  }
  if (sqlite3_prepare_v2(db_.handle(),
                         "INSERT INTO messages (topic_id, writer_id, writer_sequence, sim_time_s, tick, receive_time_ns, data) "
                         "VALUES (?, ?, ?, ?, ?, ?, ?)",
                         -1, &insert_message_, nullptr) != SQLITE_OK)
    fail(db_.handle(), path, "cannot prepare the message insert");
}

Writer::~Writer() {
  try {
    commit();
  } catch (...) {
    // Destruction must not throw; what was committed before stays.
  }
  sqlite3_finalize(insert_message_);
}

void Writer::begin() {
  if (in_transaction_) return;
  db_.exec("BEGIN");
  in_transaction_ = true;
}

void Writer::commit() {
  if (!in_transaction_) return;
  db_.exec("COMMIT");
  in_transaction_ = false;
}

void Writer::set_metadata(const std::string& key, const std::string& value) {
  begin();
  Statement s(db_, "INSERT INTO metadata (key, value) VALUES (?, ?) ON CONFLICT(key) DO UPDATE SET value = excluded.value");
  s.text(1, key);
  s.text(2, value);
  s.row();
}

std::int64_t Writer::topic_id(const std::string& name, const std::string& type) {
  if (const auto it = topic_ids_.find(name); it != topic_ids_.end()) return it->second;
  Statement s(db_, "INSERT INTO topics (name, type) VALUES (?, ?)");
  s.text(1, name);
  s.text(2, type);
  s.row();
  return topic_ids_[name] = sqlite3_last_insert_rowid(db_.handle());
}

std::int64_t Writer::writer_id(const std::string& guid, const std::string& participant) {
  if (const auto it = writers_.find(guid); it != writers_.end()) {
    // A writer first seen before its participant's name was known gets the name when it is.
    if (it->second.second.empty() && !participant.empty()) {
      Statement s(db_, "UPDATE writers SET participant = ? WHERE id = ?");
      s.text(1, participant);
      s.integer(2, it->second.first);
      s.row();
      it->second.second = participant;
    }
    return it->second.first;
  }
  Statement s(db_, "INSERT INTO writers (guid, participant) VALUES (?, ?)");
  s.text(1, guid);
  s.text(2, participant);
  s.row();
  const auto id = sqlite3_last_insert_rowid(db_.handle());
  writers_[guid] = {id, participant};
  return id;
}

void Writer::add(const Message& m) {
  begin();
  sqlite3_stmt* s = insert_message_;
  sqlite3_reset(s);
  sqlite3_bind_int64(s, 1, topic_id(m.topic, m.type));
  sqlite3_bind_int64(s, 2, writer_id(m.writer_guid, m.writer_participant));
  // SQLite integers are signed 64-bit: unsigned values are stored as their two's-complement bit pattern.
  sqlite3_bind_int64(s, 3, static_cast<std::int64_t>(m.writer_sequence));
  // SQLite has no NaN (it would store NULL anyway): a forged stamp that is not a number is stored as NULL.
  if (std::isnan(m.sim_time_s)) sqlite3_bind_null(s, 4); else sqlite3_bind_double(s, 4, m.sim_time_s);
  sqlite3_bind_int64(s, 5, static_cast<std::int64_t>(m.tick));
  sqlite3_bind_int64(s, 6, m.receive_time_ns);
  sqlite3_bind_blob(s, 7, m.data.data(), static_cast<int>(m.data.size()), SQLITE_STATIC);
  if (sqlite3_step(s) != SQLITE_DONE) fail(db_.handle(), db_.path(), "cannot store a message");
  ++added_;
}

std::map<std::string, std::uint64_t> Writer::last_sequences() {
  std::map<std::string, std::uint64_t> out;
  Statement q(db_, "SELECT w.guid, max(m.writer_sequence) FROM messages m JOIN writers w ON w.id = m.writer_id GROUP BY m.writer_id");
  while (q.row()) out[q.column_text(0)] = static_cast<std::uint64_t>(q.column_int(1));
  return out;
}

Reader::Reader(const std::string& path) : db_(path, true, false) { check_schema(db_); }

std::map<std::string, std::string> read_metadata(Database& db) {
  std::map<std::string, std::string> out;
  Statement q(db, "SELECT key, value FROM metadata");
  while (q.row()) out[q.column_text(0)] = q.column_text(1);
  return out;
}

std::map<std::string, std::string> Writer::metadata() { return read_metadata(db_); }
std::map<std::string, std::string> Reader::metadata() { return read_metadata(db_); }

std::vector<TopicSummary> Reader::topics() {
  std::vector<TopicSummary> out;
  Statement q(db_,
              "SELECT t.name, t.type, count(m.id), min(m.sim_time_s), max(m.sim_time_s) FROM topics t "
              "LEFT JOIN messages m ON m.topic_id = t.id GROUP BY t.id ORDER BY t.name");
  while (q.row())
    out.push_back({q.column_text(0), q.column_text(1), static_cast<std::uint64_t>(q.column_int(2)), q.column_double(3), q.column_double(4)});
  return out;
}

void Reader::for_each(const std::string& topic, const std::function<void(const Message&)>& visit) {
  Statement q(db_,
              "SELECT t.name, t.type, w.guid, w.participant, m.writer_sequence, m.sim_time_s, m.tick, m.receive_time_ns, m.data "
              "FROM messages m JOIN topics t ON t.id = m.topic_id JOIN writers w ON w.id = m.writer_id "
              "WHERE ?1 = '' OR t.name = ?1 ORDER BY m.id");
  q.text(1, topic);
  Message m;
  while (q.row()) {
    m.topic = q.column_text(0);
    m.type = q.column_text(1);
    m.writer_guid = q.column_text(2);
    m.writer_participant = q.column_text(3);
    m.writer_sequence = static_cast<std::uint64_t>(q.column_int(4));
    m.sim_time_s = sqlite3_column_type(q.get(), 5) == SQLITE_NULL ? std::numeric_limits<double>::quiet_NaN() : q.column_double(5);
    m.tick = static_cast<std::uint64_t>(q.column_int(6));
    m.receive_time_ns = q.column_int(7);
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(q.get(), 8));
    m.data.assign(blob, blob + sqlite3_column_bytes(q.get(), 8));
    visit(m);
  }
}

}  // namespace gnc::recording
