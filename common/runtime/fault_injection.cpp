#include "runtime/fault_injection.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <string_view>

namespace gnc::runtime {
namespace {
std::atomic<bool> g_hang{false};
std::atomic<bool> g_slow{false};
extern "C" void on_hang_signal(int) { g_hang.store(true); }
extern "C" void on_slow_signal(int) { g_slow.store(!g_slow.load()); }

bool has_mode(std::string_view modes, std::string_view mode) {
  while (!modes.empty()) {
    const auto comma = modes.find(',');
    if (modes.substr(0, comma) == mode) return true;
    if (comma == std::string_view::npos) break;
    modes.remove_prefix(comma + 1);
  }
  return false;
}

void handle(int signal, void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  sigaction(signal, &action, nullptr);
}
}  // namespace

void install_fault_injection() {
  const char* modes = std::getenv("GNC_FAULT_INJECTION");
  if (modes == nullptr) return;
  if (has_mode(modes, "hang-on-sigusr2")) handle(SIGUSR2, on_hang_signal);
  if (has_mode(modes, "slow-on-sigusr1")) handle(SIGUSR1, on_slow_signal);
}

bool hang_injected() { return g_hang.load(); }
bool slow_injected() { return g_slow.load(); }

}  // namespace gnc::runtime
