// The topology file is validated at load: anything a service could misread is an error naming file and key.
#include "runtime/topology.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>
#include <vector>

namespace gnc::runtime {
namespace {

std::string write_file(const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto path = std::filesystem::temp_directory_path() / ("gnc-topology-" + std::to_string(::getpid()) + "-" + info->name() + ".json");
  std::ofstream(path) << text;
  return path.string();
}

TEST(Topology, TheRepositoryFileNamesEveryServiceAndTheLockstepPeers) {
  const auto t = load_topology(default_topology_path());
  const auto& eph = t.of("gnc-ephemeris");
  // The vehicle cannot fly a tick without its truth (actuator) or its command (planner): both hold the clock.
  ASSERT_EQ(eph.lockstep_required, (std::vector<std::string>{"gnc-actuator-sim", "gnc-attitude-planner"}));
  ASSERT_EQ(eph.lockstep_optional, std::vector<std::string>{"gnc-thermal-monitor"});
  for (const auto* name : {"gnc-actuator-sim", "gnc-thermal-monitor", "gnc-attitude-planner", "gnc-rendezvous-planner"})
    EXPECT_TRUE(t.of(name).writes.count("system/health")) << name;
  // Every topic someone reads is written by some service or the ground.
  for (const auto& [name, p] : t.participants)
    for (const auto& topic : p.reads) {
      bool written = false;
      for (const auto& [other, q] : t.participants) written = written || q.writes.count(topic);
      EXPECT_TRUE(written) << name << " reads " << topic << " which nobody writes";
    }
  EXPECT_THROW(t.of("gnc-intruder"), TopologyError);
}

TEST(Topology, ServicesReadingExcludeTheGroundToolsAndObservers) {
  const auto path = write_file(R"({"topics": {"a/b": {}, "c/d": {}},
    "participants": {"p": {"reads": ["a/b"]}, "q": {"reads": ["a/b", "c/d"]}, "gnc-ground": {"reads": ["a/b"]},
                     "rec": {"reads": ["a/b", "c/d"], "observer": true}, "r": {"reads": ["c/d"], "observer": false}}})");
  const auto t = load_topology(path);
  EXPECT_TRUE(t.of("rec").observer);
  EXPECT_FALSE(t.of("q").observer);
  EXPECT_EQ(t.services_reading("a/b"), (std::set<std::string>{"p", "q"}));
  EXPECT_EQ(t.services_reading("c/d"), (std::set<std::string>{"q", "r"}));
  EXPECT_EQ(t.observers_reading("c/d"), std::set<std::string>{"rec"});
  EXPECT_TRUE(t.observers_reading("e/f").empty());
  std::filesystem::remove(path);
}

TEST(Topology, ObserverMustBeABoolean) {
  const auto path = write_file(R"({"topics": {}, "participants": {"rec": {"observer": "yes"}}})");
  try {
    load_topology(path);
    FAIL() << "accepted a non-boolean observer";
  } catch (const TopologyError& e) {
    EXPECT_NE(std::string(e.what()).find("participants.rec.observer: must be true or false"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Topology, ServicesReadingOfTheRepositoryFileLeaveOutTheRecorder) {
  const auto t = load_topology(default_topology_path());
  ASSERT_TRUE(t.of("gnc-record").observer);
  // The recorder reads every topic; no command waits for its ack.
  EXPECT_EQ(t.of("gnc-record").reads, t.topics);
  EXPECT_EQ(t.services_reading("ground/command"), (std::set<std::string>{"gnc-ephemeris", "gnc-thermal-monitor", "gnc-attitude-planner"}));
}

TEST(Topology, ReplayDomainsAreDisjointFromTheFlightDomains) {
  const auto t = load_topology(default_topology_path());
  // The default flight domain (7) and every test domain (< 160) are outside; the bus accepts ids up to 200.
  EXPECT_GT(t.replay_domain_min, 160);
  EXPECT_LE(t.replay_domain_max, 200);
  EXPECT_LE(t.replay_domain_min, t.replay_domain_max);
  for (const char* bad : {R"({"topics": {}, "participants": {}, "replay": {"domains": {"min": 190}}})",
                          R"({"topics": {}, "participants": {}, "replay": {"domains": {"min": 190, "max": 180}}})",
                          R"({"topics": {}, "participants": {}, "replay": {"domains": {"min": 190, "max": 250}}})"}) {
    const auto path = write_file(bad);
    EXPECT_THROW(load_topology(path), TopologyError) << bad;
    std::filesystem::remove(path);
  }
  const auto none = write_file(R"({"topics": {}, "participants": {}})");
  const auto t2 = load_topology(none);
  EXPECT_GT(t2.replay_domain_min, t2.replay_domain_max);  // no replay domain at all
  std::filesystem::remove(none);
}

TEST(Topology, ServicesReadingSkipsUnreadTopics) {
  const auto path = write_file(R"({"topics": {"a/b": {}, "c/d": {}},
    "participants": {"p": {"reads": ["a/b"]}, "q": {"reads": ["a/b", "c/d"]}, "gnc-ground": {"reads": ["a/b"]}}})");
  const auto t = load_topology(path);
  EXPECT_EQ(t.services_reading("c/d"), std::set<std::string>{"q"});
  EXPECT_TRUE(t.services_reading("e/f").empty());
  std::filesystem::remove(path);
}

TEST(Topology, UnknownTopicIsAnErrorNamingTheKey) {
  const auto path = write_file(R"({"topics": {"a/b": {}}, "participants": {"p": {"reads": ["a/c"]}}})");
  try {
    load_topology(path);
    FAIL() << "accepted an unknown topic";
  } catch (const TopologyError& e) {
    EXPECT_NE(std::string(e.what()).find("participants.p.reads: unknown topic 'a/c'"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Topology, LockstepPeerMustBeAParticipant) {
  const auto path = write_file(R"({"topics": {}, "participants": {"clock": {"lockstep": {"required": ["ghost"]}}}})");
  EXPECT_THROW(load_topology(path), TopologyError);
  std::filesystem::remove(path);
}

TEST(Topology, PacingObserverMustBeAnObserverWritingHealthAndTheClockMustReadIt) {
  const auto text = [](const std::string& clock_reads, const std::string& paced_by, bool observer) {
    return R"({"topics": {"system/health": {}}, "participants": {"clock": {"reads": [)" + clock_reads +
           R"(], "lockstep": {"paced_by": )" + paced_by + R"(}}, "rec": {"writes": ["system/health"], "observer": )" +
           (observer ? "true" : "false") + "}}}";
  };
  const auto good = write_file(text(R"("system/health")", R"({"rec": 1000})", true));
  EXPECT_EQ(load_topology(good).of("clock").lockstep_paced_by, (std::map<std::string, std::uint64_t>{{"rec", 1000}}));
  std::filesystem::remove(good);
  for (const auto& [reads, paced_by, observer] :
       std::vector<std::tuple<std::string, std::string, bool>>{{R"("system/health")", R"({"rec": 1000})", false},
                                                               {"", R"({"rec": 1000})", true},
                                                               {R"("system/health")", R"({"rec": 0})", true},
                                                               {R"("system/health")", R"({"rec": -5})", true},
                                                               {R"("system/health")", R"({"ghost": 10})", true},
                                                               {R"("system/health")", R"(["rec"])", true}}) {
    const auto bad = write_file(text(reads, paced_by, observer));
    EXPECT_THROW(load_topology(bad), TopologyError) << reads << " " << paced_by << " observer " << observer;
    std::filesystem::remove(bad);
  }
  // The repository's clock is paced by the flight recorder.
  EXPECT_EQ(load_topology(default_topology_path()).of("gnc-ephemeris").lockstep_paced_by.count("gnc-record"), 1u);
}

TEST(Topology, UnknownKeyAndBadJsonAreErrors) {
  const auto a = write_file(R"({"topics": {}, "participants": {"p": {"read": []}}})");
  EXPECT_THROW(load_topology(a), TopologyError);
  const auto b = write_file("{ not json");
  EXPECT_THROW(load_topology(b), TopologyError);
  EXPECT_THROW(load_topology("/nonexistent/topology.json"), TopologyError);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

}  // namespace
}  // namespace gnc::runtime
