#include "replayer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "bus/bus.hpp"
#include "bus/topic_types.hpp"
#include "recording/cdr_decode.hpp"
#include "recording/recording.hpp"
#include "recording/replay_pace.hpp"
#include "runtime/shutdown.hpp"
#include "runtime/topology.hpp"

namespace gnc::replay {
namespace {

using Clock = std::chrono::steady_clock;

// One topic's writer, type-erased: publishes a recorded message's bytes as the typed sample.
struct TopicWriter {
  std::shared_ptr<void> writer;
  std::function<bool(const std::vector<std::uint8_t>&)> publish;
  std::function<int()> matched;
  std::function<bool()> drain;  // waits (bounded) until every matched reader acknowledged what was written
};

TopicWriter make_writer(bus::Bus& bus, const std::string& topic) {
  TopicWriter out;
  const bool known = bus::visit_topic(topic, [&]<typename T, typename PubSub>(const bus::TopicSpec& spec) {
    auto w = std::make_shared<bus::Writer<T, PubSub>>(bus, spec);
    out.publish = [w](const std::vector<std::uint8_t>& bytes) { return w->write(recording::decode_cdr<T>(bytes)); };
    out.matched = [w] { return w->matched(); };
    out.drain = [w] { return w->wait_for_acknowledgments(std::chrono::milliseconds(5000)); };
    out.writer = w;
  });
  if (!known) throw std::invalid_argument("the recording holds topic '" + topic + "', which this build does not know");
  return out;
}

void check_domain(int domain_id) {
  const auto topology = runtime::load_topology(runtime::default_topology_path());
  if (domain_id < topology.replay_domain_min || domain_id > topology.replay_domain_max)
    throw std::invalid_argument("domain " + std::to_string(domain_id) + " is not a replay domain (" +
                                std::to_string(topology.replay_domain_min) + ".." + std::to_string(topology.replay_domain_max) +
                                " in the topology): a replay never reaches a flight domain");
}

}  // namespace

ReplaySummary replay(const ReplayOptions& o) {
  if (!(o.speed > 0.0) || !std::isfinite(o.speed)) throw std::invalid_argument("--speed must be a positive number");
  check_domain(o.domain_id);
  std::unique_ptr<recording::Reader> rec;
  try {
    rec = std::make_unique<recording::Reader>(o.recording);
  } catch (const recording::RecordingError& e) {
    throw std::invalid_argument(e.what());
  }
  std::vector<std::string> topics;
  for (const auto& t : rec->topics())
    if (t.messages > 0 && (o.topics.empty() || std::find(o.topics.begin(), o.topics.end(), t.name) != o.topics.end()))
      topics.push_back(t.name);
  for (const auto& wanted : o.topics)
    if (std::find(topics.begin(), topics.end(), wanted) == topics.end())
      throw std::invalid_argument("--topics: the recording has no samples of '" + wanted + "'");

  bus::Bus bus({o.domain_id, o.profiles, "gnc-replay", o.security});
  std::map<std::string, TopicWriter> writers;
  for (const auto& t : topics) writers.emplace(t, make_writer(bus, t));
  // A replay nobody hears is lost: wait (bounded) for a first reader, as a late viewer would miss the start.
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.wait_readers_s));
  const auto anyone = [&] { return std::any_of(writers.begin(), writers.end(), [](const auto& w) { return w.second.matched() > 0; }); };
  while (!anyone() && Clock::now() < until && !runtime::shutdown_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (!anyone()) std::cerr << "gnc-replay: no reader on domain " << o.domain_id << " after " << o.wait_readers_s << " s; replaying anyway\n";

  ReplaySummary summary;
  recording::ReplayPace pace(o.speed, o.as_fast_as_possible);
  bool first = true;
  std::uint64_t since_drain = 0;
  const auto start = Clock::now();
  rec->for_each("", [&](const recording::Message& m) {
    if (summary.interrupted) return;
    const auto w = writers.find(m.topic);
    if (w == writers.end()) return;
    if (!(m.sim_time_s >= o.from_sim_s && m.sim_time_s <= o.to_sim_s)) return;  // a NaN stamp is outside any range
    const double due = pace.due_wall_s(m.sim_time_s);
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(due)));
    if (runtime::shutdown_requested()) {
      summary.interrupted = true;
      return;
    }
    const bool ok = w->second.publish(m.data);
    ++(ok ? summary.published : summary.failed)[m.topic];
    if (std::isfinite(m.sim_time_s)) {
      if (first) summary.sim_start_s = m.sim_time_s, first = false;
      summary.sim_end_s = std::max(summary.sim_end_s, m.sim_time_s);
    }
    // As fast as possible, a writer's KEEP_LAST history could overwrite what a slow reader has not yet received.
    if (o.as_fast_as_possible && ++since_drain >= 20) {
      since_drain = 0;
      for (auto& [_, tw] : writers) tw.drain();
    }
  });
  for (auto& [_, tw] : writers) tw.drain();
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace gnc::replay
