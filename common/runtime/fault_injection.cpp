#include "runtime/fault_injection.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <string_view>

namespace gnc::runtime {
namespace {
std::atomic<bool> g_hang{false};
extern "C" void on_hang_signal(int) { g_hang.store(true); }
}  // namespace

void install_fault_injection() {
  const char* mode = std::getenv("GNC_FAULT_INJECTION");
  if (mode == nullptr || std::string_view(mode) != "hang-on-sigusr2") return;
  struct sigaction action {};
  action.sa_handler = on_hang_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGUSR2, &action, nullptr);
}

bool hang_injected() { return g_hang.load(); }

}  // namespace gnc::runtime
