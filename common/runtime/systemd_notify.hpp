#pragma once
// The service's side of systemd's notification protocol (sd_notify(3), libsystemd), for the installed units
// (deploy/systemd/iss-gnc@.service: Type=notify, WatchdogSec=): READY=1 once the service runs its loop,
// WATCHDOG=1 from the same logic loop that asserts the DDS liveliness, STOPPING=1 on the way out. A hung loop stops
// the pings and systemd kills and restarts the unit, as the launcher does for a lost liveliness. Outside systemd
// ($NOTIFY_SOCKET unset) every call does nothing.
#include <chrono>

namespace gnc::runtime {

class SystemdNotifier {
 public:
  SystemdNotifier();
  void ready();
  // Pings the watchdog when a quarter of its interval has passed since the last ping (systemd asks for at least
  // one per half interval).
  void alive(std::chrono::steady_clock::time_point now);
  void stopping();
  bool watchdog_enabled() const { return period_.count() > 0; }

 private:
  std::chrono::microseconds period_{0};
  std::chrono::steady_clock::time_point last_ping_{};
};

}  // namespace gnc::runtime
