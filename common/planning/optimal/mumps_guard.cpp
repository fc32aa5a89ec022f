#include "planning/optimal/mumps_guard.hpp"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace {

using DmumpsFn = void (*)(void*);

DmumpsFn real_dmumps() {
  static const DmumpsFn fn = reinterpret_cast<DmumpsFn>(dlsym(RTLD_NEXT, "dmumps_c"));
  return fn;
}

std::mutex& mumps_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

extern "C" void dmumps_c(void* id) {
  const DmumpsFn fn = real_dmumps();
  if (fn == nullptr) {
    std::fputs("gnc planner: the real dmumps_c was not found behind the MUMPS guard\n", stderr);
    std::abort();
  }
  const std::lock_guard<std::mutex> lock(mumps_mutex());
  fn(id);
}

namespace gnc::planning::optimal {

bool mumps_guard_active() { return real_dmumps() != nullptr; }

}  // namespace gnc::planning::optimal
