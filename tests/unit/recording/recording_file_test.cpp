// The recording file (docs/recording.md): what is stored comes back bit for bit and in order, a recording is never
// overwritten, an appending writer continues it, anything that is not a recording is refused with the reason, and
// a crash loses only what was not committed.
#include "recording/recording.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "test_files.hpp"

namespace gnc::recording {
namespace {

using test::TempPath;

Message message(const std::string& topic, std::uint64_t seq, double t_s, std::uint64_t tick, const std::string& guid = "00ff",
                const std::string& participant = "gnc-ephemeris") {
  Message m;
  m.topic = topic;
  m.type = "gnc::Type" + topic.substr(0, 1);
  m.writer_guid = guid;
  m.writer_participant = participant;
  m.writer_sequence = seq;
  m.sim_time_s = t_s;
  m.tick = tick;
  m.receive_time_ns = 1'700'000'000'000'000'000 + static_cast<std::int64_t>(seq);
  m.data = {0x00, 0x01, static_cast<std::uint8_t>(seq), 0x00, 0xff};
  return m;
}

std::vector<Message> read_all(const std::string& path, const std::string& topic = "") {
  Reader r(path);
  std::vector<Message> out;
  r.for_each(topic, [&](const Message& m) { out.push_back(m); });
  return out;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RecordingFile, MessagesComeBackExactlyAndInArrivalOrder) {
  TempPath file;
  {
    Writer w(file.str(), OpenMode::kCreate);
    w.set_metadata("domain_id", "42");
    w.add(message("b/topic", 1, 0.1, 1));
    w.add(message("a/topic", 7, 0.2, 2, "11aa", "gnc-ground"));
    // Unsigned 64-bit fields beyond INT64_MAX (a forged tick) survive SQLite's signed integers.
    w.add(message("b/topic", std::numeric_limits<std::uint64_t>::max(), -1.5, std::numeric_limits<std::uint64_t>::max()));
    // A stamp that is not a number (forged) is kept too; SQLite has no NaN, it comes back as NaN all the same.
    w.add(message("n/topic", 3, std::nan(""), 9));
    EXPECT_EQ(w.added(), 4u);
  }
  const auto all = read_all(file.str());
  ASSERT_EQ(all.size(), 4u);
  EXPECT_TRUE(std::isnan(all[3].sim_time_s));
  EXPECT_EQ(all[3].tick, 9u);
  EXPECT_EQ(all[0].topic, "b/topic");
  EXPECT_EQ(all[1].topic, "a/topic");
  EXPECT_EQ(all[1].writer_participant, "gnc-ground");
  EXPECT_EQ(all[1].writer_guid, "11aa");
  EXPECT_EQ(all[1].writer_sequence, 7u);
  EXPECT_EQ(all[1].type, "gnc::Typea");
  EXPECT_EQ(all[1].data, message("a/topic", 7, 0.2, 2).data);
  EXPECT_EQ(all[1].receive_time_ns, 1'700'000'000'000'000'007);
  EXPECT_EQ(all[2].writer_sequence, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(all[2].tick, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(all[2].sim_time_s, -1.5);
  EXPECT_EQ(read_all(file.str(), "b/topic").size(), 2u);
  EXPECT_TRUE(read_all(file.str(), "c/none").empty());
  Reader r(file.str());
  const auto meta = r.metadata();
  EXPECT_EQ(meta.at("format"), kFormatName);
  EXPECT_EQ(meta.at("schema_version"), std::to_string(kSchemaVersion));
  EXPECT_EQ(meta.at("domain_id"), "42");
  const auto topics = r.topics();
  ASSERT_EQ(topics.size(), 3u);
  EXPECT_EQ(topics[0].name, "a/topic");
  EXPECT_EQ(topics[0].messages, 1u);
  EXPECT_EQ(topics[1].messages, 2u);
  EXPECT_EQ(topics[1].first_sim_time_s, -1.5);
  EXPECT_EQ(topics[1].last_sim_time_s, 0.1);
}

TEST(RecordingFile, AnExistingFileIsNeverOverwritten) {
  TempPath file;
  { Writer(file.str(), OpenMode::kCreate).add(message("a/b", 1, 0, 0)); }
  EXPECT_NE(error_of([&] { Writer(file.str(), OpenMode::kCreate); }).find("exists"), std::string::npos);
  EXPECT_EQ(read_all(file.str()).size(), 1u);
}

TEST(RecordingFile, AppendContinuesTheFileAndItsWriters) {
  TempPath file;
  {
    Writer w(file.str(), OpenMode::kAppend);  // no file yet: starts one
    w.add(message("a/b", 1, 0, 0, "aa", ""));
    w.add(message("a/b", 2, 0, 1, "aa", ""));
    w.add(message("a/b", 5, 0, 1, "bb", "gnc-actuator-sim"));
  }
  Writer w(file.str(), OpenMode::kAppend);
  const auto last = w.last_sequences();
  EXPECT_EQ(last, (std::map<std::string, std::uint64_t>{{"aa", 2}, {"bb", 5}}));
  w.add(message("a/b", 3, 0, 2, "aa", "gnc-ephemeris"));  // the name learned later fills in the writer
  w.commit();
  const auto all = read_all(file.str());
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].writer_participant, "gnc-ephemeris");
  EXPECT_EQ(all[3].writer_sequence, 3u);
}

TEST(RecordingFile, WhatIsNotARecordingIsRefusedWithTheReason) {
  TempPath text(".txt");
  std::ofstream(text.str()) << "t_s,q_w\n0,1\n";
  EXPECT_NE(error_of([&] { Reader r(text.str()); }).find("not an SQLite database"), std::string::npos);
  EXPECT_NE(error_of([&] { Writer w(text.str(), OpenMode::kAppend); }).find("not an"), std::string::npos);
  TempPath missing;
  EXPECT_NE(error_of([&] { Reader r(missing.str()); }).find("cannot open"), std::string::npos);

  TempPath other;
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(other.str().c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE t (x)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_NE(error_of([&] { Reader r(other.str()); }).find("no recording tables"), std::string::npos);

  TempPath newer;
  { Writer(newer.str(), OpenMode::kCreate).set_metadata("schema_version", "2"); }
  EXPECT_NE(error_of([&] { Reader r(newer.str()); }).find("schema version 2, this build reads 1"), std::string::npos);
}

TEST(RecordingFile, AKilledWriterLosesOnlyWhatItHadNotCommitted) {
  TempPath file;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    Writer w(file.str(), OpenMode::kCreate);
    for (std::uint64_t s = 1; s <= 10; ++s) w.add(message("a/b", s, 0.1 * static_cast<double>(s), s));
    w.commit();
    for (std::uint64_t s = 11; s <= 15; ++s) w.add(message("a/b", s, 0.1 * static_cast<double>(s), s));
    ::kill(::getpid(), SIGKILL);  // no destructor, no commit: as a kill -9 mid-transaction
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  const auto all = read_all(file.str());
  ASSERT_EQ(all.size(), 10u);
  EXPECT_EQ(all.back().writer_sequence, 10u);
  // The file stays a recording that the next recorder appends to.
  Writer w(file.str(), OpenMode::kAppend);
  EXPECT_EQ(w.last_sequences().at("00ff"), 10u);
}

}  // namespace
}  // namespace gnc::recording
