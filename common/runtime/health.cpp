#include "runtime/health.hpp"

#include "bus/convert.hpp"

#include <unistd.h>

namespace gnc::runtime {

HealthReporter::HealthReporter(bus::Bus& bus, std::string service)
    : writer_(bus, bus::kSystemHealth), service_(std::move(service)), insecure_(bus.insecure()) {}

void HealthReporter::update(const std::string& state, double last_tick_t_s, const HealthCounters& c,
                            const std::string& detail, bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_ < period_) return;
  last_ = now;
  gnc::ServiceHealth h;
  h.service(bus::bounded(service_, 32, "service"));
  h.header(bus::make_header(service_, ++seq_, last_tick_t_s, c.ticks));
  h.pid(static_cast<std::uint32_t>(::getpid()));
  h.state(bus::bounded(state, 16, "state"));
  h.last_tick_t_s(last_tick_t_s);
  h.ticks(c.ticks);
  h.samples_in(c.samples_in);
  h.samples_out(c.samples_out);
  h.commands_accepted(c.commands_accepted);
  h.commands_rejected(c.commands_rejected);
  h.errors(c.errors);
  h.deadline_misses(c.deadline_misses);
  h.events_dropped(c.events_dropped);
  h.duplicates_ignored(c.duplicates_ignored);
  h.writer_instances(static_cast<std::uint32_t>(c.writer_instances));
  h.restored(c.restored);
  h.samples_refused(c.samples_refused);
  h.peers_refused(c.peers_refused);
  std::vector<gnc::SampleRefusals> refusals;
  for (const auto& r : fit_refusals(c.refusals, gnc::MAX_REFUSAL_KINDS)) {
    gnc::SampleRefusals w;
    w.topic(r.topic.substr(0, 32));
    w.reason(r.reason.substr(0, 48));
    w.count(r.count);
    refusals.push_back(w);
  }
  h.refusals(refusals);
  // An unauthenticated bus is said on every sample, first, where no operator can miss it.
  h.detail((insecure_ ? "INSECURE bus (no DDS-Security): " + detail : detail).substr(0, 160));
  writer_.write(h);
}

}  // namespace gnc::runtime
