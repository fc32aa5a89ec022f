#include "topics.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "bus/bus.hpp"
#include "bus/topic_types.hpp"
#include "runtime/shutdown.hpp"

namespace gnc::ground {
namespace {

struct TopicStats {
  std::string name, type;
  std::mutex mutex;
  std::uint64_t samples = 0;
  double last_sim_t_s = 0.0;
  std::set<std::string> writers;  // participant names (or GUID prefixes when unknown)
  std::function<int()> matched;
  std::shared_ptr<void> reader;
};

std::string prefix_text(const eprosima::fastrtps::rtps::GuidPrefix_t& p) {
  char buf[8];
  std::string out;
  for (auto b : p.value) {
    std::snprintf(buf, sizeof buf, "%02x", static_cast<unsigned>(b));
    out += buf;
  }
  return out;
}

}  // namespace

int list_topics(const TopicsOptions& o) {
  bus::Bus bus({o.domain, o.profiles, "gnc-ground-topics", o.security});
  std::vector<std::unique_ptr<TopicStats>> stats;
  for (const auto& spec : bus::kAllTopics) {
    auto st = std::make_unique<TopicStats>();
    auto* s = st.get();
    bus::visit_topic(spec.name, [&]<typename T, typename PubSub>(const bus::TopicSpec& sp) {
      s->name = std::string(sp.name);
      s->type = PubSub().getName();
      auto r = std::make_shared<bus::Reader<T, PubSub>>(bus, sp, [s, &bus](const T& sample, const bus::fdds::SampleInfo& info) {
        const auto& prefix = info.sample_identity.writer_guid().guidPrefix;
        std::string who = bus.peer_authentication() ? bus.peer_authentication()->name_of(prefix) : std::string();
        std::lock_guard lock(s->mutex);
        ++s->samples;
        s->last_sim_t_s = sample.header().stamp().t_s();
        s->writers.insert(who.empty() ? prefix_text(prefix) : who);
      });
      s->matched = [r] { return r->matched(); };
      s->reader = r;
    });
    stats.push_back(std::move(st));
  }
  const auto start = std::chrono::steady_clock::now();
  // Samples arriving in the first moments include transient-local history: the rate counts from the first second.
  std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<long>(std::min(1.0, o.listen_s / 3) * 1000)));
  std::map<std::string, std::uint64_t> at_mark;
  for (auto& s : stats) {
    std::lock_guard lock(s->mutex);
    at_mark[s->name] = s->samples;
  }
  const auto mark = std::chrono::steady_clock::now();
  while (!runtime::shutdown_requested() && std::chrono::steady_clock::now() - start < std::chrono::duration<double>(o.listen_s))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const double window_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - mark).count();
  bool any = false;
  nlohmann::json list = nlohmann::json::array();
  for (auto& s : stats) {
    std::lock_guard lock(s->mutex);
    const double rate = window_s > 0 ? static_cast<double>(s->samples - at_mark[s->name]) / window_s : 0.0;
    const int matched = s->matched();
    any = any || matched > 0;
    if (o.json) {
      list.push_back({{"topic", s->name}, {"type", s->type}, {"writers_matched", matched}, {"writers", s->writers},
                      {"samples", s->samples}, {"samples_per_s", rate}, {"last_sim_t_s", s->last_sim_t_s}});
      continue;
    }
    std::string who;
    for (const auto& w : s->writers) who += (who.empty() ? "" : ",") + w;
    std::printf("%-20s %-24s %2d writer(s) %9.1f samples/s  %8llu heard  %s\n", s->name.c_str(), s->type.c_str(), matched, rate,
                static_cast<unsigned long long>(s->samples), who.c_str());
  }
  if (o.json) std::cout << nlohmann::json{{"domain", o.domain}, {"listen_s", o.listen_s}, {"topics", list}}.dump() << '\n';
  if (!any) {
    std::cerr << "gnc-ground: no writer on any topic of domain " << o.domain << " in " << o.listen_s
              << " s: nothing runs there (or nothing this identity may read)\n";
    return 3;
  }
  return 0;
}

}  // namespace gnc::ground
