#pragma once
// Service logs stamped with simulation time (docs/design.md §3): "[t=  1234.5 s] gnc-planner: message". Callable from any
// thread; text from peers is printed escaped (bus::printable), so a forged id cannot write to the operator's terminal.
#include <atomic>
#include <string>
#include <string_view>

namespace gnc::runtime {

class ServiceLog {
 public:
  explicit ServiceLog(std::string service) : service_(std::move(service)) {}
  void set_sim_time(double t_s) { t_s_ = t_s; has_time_ = true; }
  void info(std::string_view message) const;
  void warn(std::string_view message) const;
  void error(std::string_view message) const;

 private:
  void emit(const char* level, std::string_view message) const;
  std::string service_;
  std::atomic<double> t_s_{0.0};
  std::atomic<bool> has_time_{false};
};

}  // namespace gnc::runtime
