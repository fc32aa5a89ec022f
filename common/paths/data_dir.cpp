#include "paths/data_dir.hpp"

#include <cstdlib>
#include <system_error>

namespace gnc::paths {

namespace fs = std::filesystem;

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  // Without /proc (never the case on the Linux targets) the working directory stands in: the search then fails
  // with the path it tried, which the caller reports.
  return ec ? fs::current_path() : exe.parent_path();
}

fs::path data_dir() { return (executable_dir() / ".." / "share" / "iss-gnc").lexically_normal(); }

std::string data_file(const char* env_var, const std::string& relative) {
  if (const char* value = std::getenv(env_var); value && *value) return value;
  return (data_dir() / relative).string();
}

}  // namespace gnc::paths
