#include "echo.hpp"

#include <chrono>
#include <iostream>

#include "bus/bus.hpp"
#include "bus/topic_types.hpp"
#include "ground_format/format.hpp"
#include "runtime/event_queue.hpp"
#include "runtime/shutdown.hpp"

namespace gnc::ground {
namespace {

// Plans are echoed without their sample rows unless --json asks for everything.
nlohmann::json echo_json(const gnc::ManeuverPlan& p, bool json) { return to_json(p, json); }
template <typename T>
  requires requires(const T& sample) { to_json(sample); }
nlohmann::json echo_json(const T& sample, bool) {
  return to_json(sample);
}

template <typename T>
concept Echoable = requires(const T& sample) { echo_json(sample, false); };

template <typename T, typename PubSub>
int run(const EchoOptions& o, const bus::TopicSpec& spec) {
  bus::Bus bus({o.domain, o.profiles, "gnc-ground-echo", o.security});
  runtime::EventQueue events;
  long seen = 0;
  bus::Reader<T, PubSub> reader(bus, spec, [&](const T& sample, const auto&) {
    events.post([&, sample] {
      if (o.count > 0 && seen >= o.count) return;
      ++seen;
      std::cout << echo_json(sample, o.json).dump() << std::endl;
    });
  });
  const auto start = std::chrono::steady_clock::now();
  while (!runtime::shutdown_requested()) {
    events.run_for(std::chrono::milliseconds(50));
    if (o.count > 0 && seen >= o.count) break;
    if (o.duration_s > 0 && std::chrono::steady_clock::now() - start > std::chrono::duration<double>(o.duration_s)) break;
  }
  return 0;
}

}  // namespace

int echo_topic(const EchoOptions& o) {
  int code = 2;
  const bool known = bus::visit_topic(o.topic, [&]<typename T, typename PubSub>(const bus::TopicSpec& spec) {
    if constexpr (Echoable<T>) {
      code = run<T, PubSub>(o, spec);
    } else {
      std::cerr << "gnc-ground: error: echo does not print " << spec.name << " (see `gnc-ground rendezvous` for strategies)\n";
    }
  });
  if (known) return code;
  std::string names;
  for (const auto& spec : bus::kAllTopics) names += (names.empty() ? "" : ", ") + std::string(spec.name);
  std::cerr << "gnc-ground: error: unknown topic '" << o.topic << "' (known: " << names << ")\n";
  return 2;
}

}  // namespace gnc::ground
