#include "runtime/systemd_notify.hpp"

#include <cstdint>

#include <systemd/sd-daemon.h>

namespace gnc::runtime {

SystemdNotifier::SystemdNotifier() {
  std::uint64_t usec = 0;
  // > 0 only when systemd set WATCHDOG_USEC for this very process (WATCHDOG_PID, when set, must be ours).
  if (sd_watchdog_enabled(0, &usec) > 0) period_ = std::chrono::microseconds(usec / 4);
}

void SystemdNotifier::ready() { sd_notify(0, "READY=1"); }

void SystemdNotifier::alive(std::chrono::steady_clock::time_point now) {
  if (!watchdog_enabled() || now - last_ping_ < period_) return;
  sd_notify(0, "WATCHDOG=1");
  last_ping_ = now;
}

void SystemdNotifier::stopping() { sd_notify(0, "STOPPING=1"); }

}  // namespace gnc::runtime
