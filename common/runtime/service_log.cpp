#include "runtime/service_log.hpp"

#include <cstdio>
#include <mutex>

#include "bus/text.hpp"

namespace gnc::runtime {
namespace {
std::mutex g_log_mutex;
}

void ServiceLog::emit(const char* level, std::string_view message) const {
  const std::string text = bus::printable(message);
  std::lock_guard lock(g_log_mutex);
  if (has_time_)
    std::fprintf(stdout, "[t=%9.1f s] %s%s: %s\n", t_s_.load(), level, service_.c_str(), text.c_str());
  else
    std::fprintf(stdout, "[t=      --- ] %s%s: %s\n", level, service_.c_str(), text.c_str());
  std::fflush(stdout);
}

void ServiceLog::info(std::string_view m) const { emit("", m); }
void ServiceLog::warn(std::string_view m) const { emit("WARNING ", m); }
void ServiceLog::error(std::string_view m) const { emit("ERROR ", m); }

}  // namespace gnc::runtime
