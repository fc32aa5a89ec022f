#pragma once
// One rendezvous request computed in a child process with a CPU-time cap and a memory cap: a request that would
// run for hours or eat the machine is stopped by the kernel (RLIMIT_CPU, RLIMIT_AS), and the service can drop a
// computation at once on shutdown (SIGKILL of the child) without a cancellation point in every loop of the core.
// The child runs only plan_request (pure: no bus, no log) and returns the strategy's CDR encoding through a pipe.
#include <functional>
#include <string>

#include "gnc_rendezvous.h"

namespace gnc::services {

struct SandboxLimits {
  double cpu_s = 60.0;                        // CPU seconds per request
  double memory_bytes = 2.0 * 1024 * 1024 * 1024;  // address space beyond what the service already maps
};

struct SandboxResult {
  enum class Outcome { kDone, kCpuCap, kCancelled, kFailed } outcome = Outcome::kFailed;
  gnc::RendezvousStrategy strategy;  // kDone: the child's answer
  std::string reason;                // otherwise: why there is none
  double cpu_s = 0.0;                // the child's CPU time (user + system)
};

// Computes `request` with `plan` in a child process. `cancelled` is polled about every 50 ms; when it turns true
// the child is killed and the outcome is kCancelled. Never throws.
SandboxResult run_sandboxed(const gnc::RendezvousRequest& request,
                            const std::function<gnc::RendezvousStrategy(const gnc::RendezvousRequest&)>& plan,
                            const SandboxLimits& limits, const std::function<bool()>& cancelled);

}  // namespace gnc::services
