#include "planning/optimal/mumps_guard.hpp"

#include <dlfcn.h>

#include <atomic>
#include <chrono>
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

std::atomic<long long> g_calls{0}, g_busy_ns{0}, g_wait_ns{0};

long long ns_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count();
}

}  // namespace

extern "C" void dmumps_c(void* id) {
  const DmumpsFn fn = real_dmumps();
  if (fn == nullptr) {
    std::fputs("gnc planner: the real dmumps_c was not found behind the MUMPS guard\n", stderr);
    std::abort();
  }
  const auto t_ask = std::chrono::steady_clock::now();
  const std::lock_guard<std::mutex> lock(mumps_mutex());
  const auto t_got = std::chrono::steady_clock::now();
  fn(id);
  g_calls.fetch_add(1, std::memory_order_relaxed);
  g_wait_ns.fetch_add(ns_between(t_ask, t_got), std::memory_order_relaxed);
  g_busy_ns.fetch_add(ns_between(t_got, std::chrono::steady_clock::now()), std::memory_order_relaxed);
}

namespace gnc::planning::optimal {

bool mumps_guard_active() { return real_dmumps() != nullptr; }

MumpsStats mumps_stats() {
  return {g_calls.load(), 1e-9 * static_cast<double>(g_busy_ns.load()), 1e-9 * static_cast<double>(g_wait_ns.load())};
}

}  // namespace gnc::planning::optimal
