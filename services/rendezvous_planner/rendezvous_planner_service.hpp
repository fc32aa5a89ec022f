#pragma once
// gnc-rendezvous-planner: plans a rendezvous case (common/rendezvous/case_planner.hpp) on request.
//
// Topics: in rendezvous/request; out rendezvous/strategy (one per request id: OK, REJECTED with the one-line
// reason for a bad case or bad options, FAILED when no strategy exists), system/health.
// Requests are computed one at a time in a worker thread, so the logic thread keeps reporting health; the
// result is handed back to the logic thread (EventQueue) for publication.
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

namespace gnc::services {

// The strategy for one request (pure: no bus). Never throws: every failure becomes REJECTED or FAILED.
gnc::RendezvousStrategy plan_request(const gnc::RendezvousRequest& request);

class RendezvousPlannerService {
 public:
  explicit RendezvousPlannerService(runtime::ServiceRuntime& rt);
  ~RendezvousPlannerService();
  RendezvousPlannerService(const RendezvousPlannerService&) = delete;
  RendezvousPlannerService& operator=(const RendezvousPlannerService&) = delete;
  int run();

 private:
  void on_request(const gnc::RendezvousRequest& r);
  void on_result(gnc::RendezvousStrategy s);
  void worker_loop();

  runtime::ServiceRuntime& rt_;
  std::unique_ptr<bus::Writer<gnc::RendezvousStrategy, gnc::RendezvousStrategyPubSubType>> strategy_writer_;
  std::unique_ptr<bus::Reader<gnc::RendezvousRequest, gnc::RendezvousRequestPubSubType>> request_reader_;
  runtime::FinishedInstances delivered_{64};  // newest delivered strategies kept on the transient-local writer
  persist::CommandDedupe seen_requests_;  // request ids, bounded and checkpointed (a repeat is never recomputed)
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
