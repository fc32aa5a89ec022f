#pragma once
// gnc-rendezvous-planner: plans a rendezvous case (common/rendezvous/case_planner.hpp) on request.
//
// Topics: in rendezvous/request; out rendezvous/strategy (one per request id: OK, REJECTED with the one-line
// reason for a bad case or bad options, FAILED when no strategy exists), system/health.
// Requests are computed one at a time by a worker thread, each in a child process with a CPU-time and memory cap
// (request_sandbox.hpp), so the logic thread keeps reporting health and a shutdown drops a computation at once;
// the result is handed back to the logic thread (EventQueue) for publication. Before a request is queued it
// must have a UTF-8 id, fit the grid-point budget (counted from the case's windows, before any is built) and
// find room in the bounded queue; otherwise it is answered REJECTED with the reason at once. An accepted request
// is checkpointed until it is answered (held_requests.hpp): a planner killed with requests in hand answers them
// after its restart.
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "bus/bus.hpp"
#include "persist/command_dedupe.hpp"
#include "runtime/finished_instances.hpp"
#include "runtime/service_runtime.hpp"
#include "gnc_rendezvousPubSubTypes.h"
#include "held_requests.hpp"
#include "request_sandbox.hpp"

namespace gnc::services {

// The strategy for one request (pure: no bus). Never throws: every failure becomes REJECTED or FAILED.
gnc::RendezvousStrategy plan_request(const gnc::RendezvousRequest& request);

struct RequestBudget {
  double max_grid_points = 2'000'000;  // search candidates plus optimum grid of one request
  std::size_t max_queued = 4;          // waiting or computing; beyond: REJECTED "busy"
  SandboxLimits sandbox;               // CPU-time and memory caps of one computation
};

class RendezvousPlannerService {
 public:
  RendezvousPlannerService(runtime::ServiceRuntime& rt, RequestBudget budget);
  ~RendezvousPlannerService();
  RendezvousPlannerService(const RendezvousPlannerService&) = delete;
  RendezvousPlannerService& operator=(const RendezvousPlannerService&) = delete;
  int run();

 private:
  void on_request(const gnc::RendezvousRequest& r);
  // The reason to refuse `r` before queueing it, or empty.
  std::string admission_refusal(const gnc::RendezvousRequest& r);
  void reject(const gnc::RendezvousRequest& r, const std::string& reason);
  void on_result(gnc::RendezvousStrategy s);
  void on_started(const std::string& id);
  void save_checkpoint();
  // After a restart: the held requests queued again, in order; those started too often answered FAILED.
  void resume_held();
  void worker_loop();

  runtime::ServiceRuntime& rt_;
  RequestBudget budget_;
  std::unique_ptr<bus::Writer<gnc::RendezvousStrategy, gnc::RendezvousStrategyPubSubType>> strategy_writer_;
  std::unique_ptr<bus::Reader<gnc::RendezvousRequest, gnc::RendezvousRequestPubSubType>> request_reader_;
  runtime::FinishedInstances delivered_{64};  // newest delivered strategies kept on the transient-local writer
  persist::CommandDedupe seen_requests_;  // request ids, bounded and checkpointed (a repeat is never recomputed)
  HeldRequests held_;                     // accepted, not yet answered (logic thread only; checkpointed)
  std::uint64_t seq_ = 0;

  // Worker: pending requests, the one being computed.
  std::mutex mutex_;
  std::condition_variable work_ready_;
  std::deque<gnc::RendezvousRequest> pending_;
  std::string busy_with_;
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace gnc::services
