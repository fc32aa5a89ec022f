#include "request_sandbox.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>

#include "bus/cdr_codec.hpp"
#include "gnc_rendezvousPubSubTypes.h"

namespace gnc::services {
namespace {

// The child: limits, compute, answer, _exit (no destructor or atexit handler of the parent's state may run).
[[noreturn]] void child_main(int out_fd, const gnc::RendezvousRequest& request,
                             const std::function<gnc::RendezvousStrategy(const gnc::RendezvousRequest&)>& plan,
                             const SandboxLimits& limits, pid_t parent) {
  // A planner killed with -9 must not leave its computation running until the CPU cap.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(5);  // the parent died before the line above took effect
  const auto cpu = static_cast<rlim_t>(std::ceil(limits.cpu_s));
  rlimit cpu_limit{cpu, cpu + 1};  // SIGXCPU at the soft limit, SIGKILL one second later
  setrlimit(RLIMIT_CPU, &cpu_limit);
  rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  long pages = 0;
  if (std::ifstream statm("/proc/self/statm"); statm >> pages) {  // what is mapped already (DDS segments, stacks)
    const double mapped = double(pages) * double(sysconf(_SC_PAGESIZE));
    rlimit as{static_cast<rlim_t>(mapped + limits.memory_bytes), static_cast<rlim_t>(mapped + limits.memory_bytes)};
    setrlimit(RLIMIT_AS, &as);
  }
  std::string bytes;
  try {
    bytes = bus::encode_sample<gnc::RendezvousStrategy, gnc::RendezvousStrategyPubSubType>(plan(request));
  } catch (...) {
    _exit(3);
  }
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = write(out_fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(4);
    done += std::size_t(n);
  }
  _exit(0);
}

double cpu_seconds(const rusage& u) {
  return double(u.ru_utime.tv_sec) + double(u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

SandboxResult run_sandboxed(const gnc::RendezvousRequest& request,
                            const std::function<gnc::RendezvousStrategy(const gnc::RendezvousRequest&)>& plan,
                            const SandboxLimits& limits, const std::function<bool()>& cancelled) {
  SandboxResult result;
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    result.reason = std::string("cannot create a pipe: ") + std::strerror(errno);
    return result;
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    result.reason = std::string("cannot fork: ") + std::strerror(errno);
    return result;
  }
  if (pid == 0) {
    close(fds[0]);
    child_main(fds[1], request, plan, limits, parent);
  }
  close(fds[1]);
  // A backstop in wall time for a child that cannot even use its CPU (it should never be needed).
  const auto wall_cap = std::chrono::steady_clock::now() + std::chrono::duration<double>(3.0 * limits.cpu_s + 30.0);
  std::string hex;
  bool killed_by_us = false;
  for (;;) {
    if (cancelled() || std::chrono::steady_clock::now() > wall_cap) {
      killed_by_us = true;
      kill(pid, SIGKILL);
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, 50);
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    char buf[65536];
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child is done (or dead)
    hex.append(buf, std::size_t(n));
  }
  close(fds[0]);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  result.cpu_s = cpu_seconds(usage);
  if (killed_by_us) {
    result.outcome = cancelled() ? SandboxResult::Outcome::kCancelled : SandboxResult::Outcome::kCpuCap;
    result.reason = cancelled() ? "cancelled: the service is shutting down" : "wall-time cap exceeded";
    return result;
  }
  if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGXCPU || WTERMSIG(status) == SIGKILL)) {
    result.outcome = SandboxResult::Outcome::kCpuCap;
    char text[96];
    std::snprintf(text, sizeof text, "CPU-time cap of %.0f s per request exceeded", std::ceil(limits.cpu_s));
    result.reason = text;
    return result;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    result.reason = WIFSIGNALED(status) ? "the computation died (signal " + std::to_string(WTERMSIG(status)) + ")"
                                        : "the computation failed (exit " + std::to_string(WEXITSTATUS(status)) +
                                              (WEXITSTATUS(status) == 3 ? ": out of memory or no answer)" : ")");
    return result;
  }
  try {
    result.strategy = bus::decode_sample<gnc::RendezvousStrategy, gnc::RendezvousStrategyPubSubType>(hex);
    result.outcome = SandboxResult::Outcome::kDone;
  } catch (const std::exception& e) {
    result.reason = std::string("unreadable answer of the computation: ") + e.what();
  }
  return result;
}

}  // namespace gnc::services
