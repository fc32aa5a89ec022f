#include "rendezvous_planner_service.hpp"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "bus/convert.hpp"
#include "bus/text.hpp"
#include "runtime/shutdown.hpp"
#include "rendezvous/case_file.hpp"
#include "rendezvous/case_planner.hpp"

namespace gnc::services {
namespace {

namespace rdv = gnc::rendezvous;

constexpr const char* kService = "gnc-rendezvous-planner";
constexpr std::size_t kReasonBound = 200;
constexpr std::size_t kResultJsonBound = 32768;
constexpr std::size_t kManeuverBound = 64;
constexpr int kAlphaSweepBound = 1000;

// A bad request: REJECTED with this one-line reason.
struct Rejected : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string one_line(std::string text) {
  for (char& ch : text) {
    if (ch == '\n' || ch == '\r') ch = ' ';
  }
  if (text.size() > kReasonBound) text = text.substr(0, kReasonBound - 3) + "...";
  return text;
}

rdv::CasePlanOptions options_of(const gnc::RendezvousRequest& r) {
  rdv::CasePlanOptions o;
  if (!std::isfinite(r.split_alpha()) || !std::isfinite(r.cap_mps()) || !std::isfinite(r.cap_rev_mps())) {
    throw Rejected("request: split_alpha, cap_mps and cap_rev_mps must be finite");
  }
  if (r.split_alpha() >= 0.0) {
    if (r.split_alpha() > 1.0) throw Rejected("request: split_alpha must be within [0, 1] (< 0: no split)");
    o.split_alpha = r.split_alpha();
  }
  o.optimal = r.optimal();
  if (r.cap_mps() > 0.0) o.cap_per_burn_mps = r.cap_mps();
  if (r.cap_rev_mps() > 0.0) o.cap_per_revolution_mps = r.cap_rev_mps();
  if ((o.cap_per_burn_mps || o.cap_per_revolution_mps) && !o.optimal) {
    throw Rejected("request: cap_mps and cap_rev_mps need optimal");
  }
  if (o.optimal && o.split_alpha) throw Rejected("request: split and optimal are exclusive");
  o.kappa = r.kappa().to_string();
  if (r.floor_given()) {
    if (!std::isfinite(r.min_alt_km())) throw Rejected("request: min_alt_km must be finite");
    if (!o.optimal) throw Rejected("request: min_alt_km needs optimal");
    o.min_altitude_m = r.min_alt_km() * 1e3;
  }
  o.split_form = r.split_form().to_string();
  if (!o.split_form.empty() && o.split_form != "11" && o.split_form != "15" && o.split_form != "16") {
    throw Rejected("request: split_form must be 11, 15 or 16");
  }
  if (r.alpha_sweep() < 0 || r.alpha_sweep() > kAlphaSweepBound) {
    throw Rejected("request: alpha_sweep must be within [0, 1000]");
  }
  o.alpha_sweep = r.alpha_sweep();
  if (const std::string predictor = r.retarget().to_string(); !predictor.empty()) {
    if (predictor != "flown" && predictor != "linear") throw Rejected("request: retarget must be flown or linear");
    o.retarget = rdv::retarget_predictor_from(predictor);
  }
  return o;
}

}  // namespace

gnc::RendezvousStrategy plan_request(const gnc::RendezvousRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  gnc::RendezvousStrategy s;
  s.request_id(request.request_id());
  s.status("OK");
  s.miss_km(-1.0);
  try {
    const rdv::CasePlanOptions options = options_of(request);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(request.case_json().to_string());
    } catch (const nlohmann::json::parse_error& e) {
      throw Rejected(std::string("case_json: not valid JSON (") + e.what() + ")");
    }
    rdv::CasePlanResult r;
    try {
      const rdv::RendezvousCase c = rdv::parse_case(j, "case_json");
      r = rdv::plan_case(c, options);
    } catch (const rdv::CaseFileError& e) {
      const std::string what = e.what();
      // No strategy within the caps is a failure of the request, not a malformed one.
      if (what.find("optimum: no solution") != std::string::npos) {
        s.status("FAILED");
        s.reason(one_line(what));
        return s;
      }
      throw Rejected(what);
    }
    s.method(r.method.substr(0, 16));
    s.kappa(r.kappa);
    s.total_dv_mps(r.chosen.total_dv_mps());
    s.max_burn_mps(r.chosen.max_burn_mps());
    s.residual_mps(r.residual.max_abs_mps);
    if (r.propagation) s.miss_km(r.propagation->miss_distance_m / 1e3);
    s.lower_bound_mps(r.lower_bound.total_mps);
    s.maneuver_count(static_cast<std::uint32_t>(r.chosen.maneuvers.size()));
    std::vector<gnc::RendezvousManeuver> maneuvers;
    for (const auto& m : r.chosen.maneuvers) {
      if (maneuvers.size() == kManeuverBound) break;
      gnc::RendezvousManeuver w;
      w.psi_rad(m.psi_rad);
      w.T_mps(m.t_mps);
      w.N_mps(m.n_mps);
      w.W_mps(m.w_mps);
      maneuvers.push_back(w);
    }
    s.maneuvers(maneuvers);
    nlohmann::json out = rdv::case_plan_json(r);
    out["request_id"] = request.request_id().to_string();
    const std::string text = out.dump();
    std::string reason;
    for (const auto& m : r.messages) {
      if (m.find("cap") != std::string::npos) reason += (reason.empty() ? "" : "; ") + m;
    }
    if (text.size() <= kResultJsonBound) {
      s.result_json(text);
    } else {
      reason += std::string(reason.empty() ? "" : "; ") + "result_json omitted (" + std::to_string(text.size()) +
                " bytes > 32768)";
    }
    if (r.chosen.maneuvers.size() > kManeuverBound) {
      reason += (reason.empty() ? "" : "; ") + std::to_string(r.chosen.maneuvers.size()) +
                " maneuvers, the first 64 on the wire";
    }
    s.reason(one_line(reason));
  } catch (const Rejected& e) {
    s.status("REJECTED");
    s.reason(one_line(e.what()));
  } catch (const std::exception& e) {
    s.status("FAILED");
    s.reason(one_line(std::string("internal error: ") + e.what()));
  }
  s.compute_s(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return s;
}

RendezvousPlannerService::RendezvousPlannerService(runtime::ServiceRuntime& rt, RequestBudget budget)
    : rt_(rt), budget_(budget) {
  if (const auto& saved = rt_.restored_state()) {
    try {
      seen_requests_ = persist::CommandDedupe::from_json(saved->at("seen_requests"));
      rt_.counters().restored = true;
    } catch (const std::exception& e) {
      rt_.log().error(std::string("checkpoint unusable (") + e.what() + "); request ids forgotten");
    }
    try {
      // A checkpoint written before requests were held has none.
      if (saved->contains("in_hand")) held_ = HeldRequests::from_json(saved->at("in_hand"));
    } catch (const std::exception& e) {
      rt_.log().error(std::string("held requests unusable (") + e.what() + "); they are not answered");
    }
  }
  strategy_writer_ = rt_.writer<gnc::RendezvousStrategy, gnc::RendezvousStrategyPubSubType>(bus::kRendezvousStrategy);
  resume_held();
  request_reader_ = rt_.reader<gnc::RendezvousRequest, gnc::RendezvousRequestPubSubType>(
      bus::kRendezvousRequest, [this](const gnc::RendezvousRequest& r) { on_request(r); });
  worker_ = std::thread([this] { worker_loop(); });
}

void RendezvousPlannerService::resume_held() {
  std::vector<std::string> given_up;
  for (const auto& h : held_.all()) {
    const std::string id = h.request.request_id().to_string();
    if (h.starts >= HeldRequests::kMaxStarts) {
      given_up.push_back(id);
      continue;
    }
    rt_.log().info("request " + id + " resumed after a restart (" + std::to_string(h.starts) + " computation(s) started before)");
    pending_.push_back(h.request);
  }
  for (const auto& id : given_up) {
    gnc::RendezvousStrategy s;
    s.request_id(id);
    s.status("FAILED");
    s.reason("the planner restarted " + std::to_string(HeldRequests::kMaxStarts) +
             " times while computing this request; not tried again");
    s.miss_km(-1.0);
    on_result(s);
  }
}

void RendezvousPlannerService::save_checkpoint() {
  rt_.checkpoint({{"seen_requests", seen_requests_.to_json()}, {"in_hand", held_.to_json()}});
}

void RendezvousPlannerService::on_started(const std::string& id) {
  if (held_.started(id)) save_checkpoint();
}

RendezvousPlannerService::~RendezvousPlannerService() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  if (worker_.joinable()) worker_.join();
}

std::string RendezvousPlannerService::admission_refusal(const gnc::RendezvousRequest& r) {
  const std::string id = r.request_id().to_string();
  if (id.empty()) return "request_id is empty";
  if (!bus::valid_utf8(id)) return "request_id is not UTF-8";
  // Checked here, not only by the computation, because an accepted request is checkpointed as JSON text.
  if (!bus::valid_utf8(r.case_json().to_string())) return "case_json is not UTF-8";
  if (!bus::valid_utf8(r.kappa().to_string())) return "kappa is not UTF-8";
  try {
    (void)options_of(r);
  } catch (const Rejected& e) {
    return e.what();
  }
  {
    std::lock_guard lock(mutex_);
    const std::size_t in_hand = pending_.size() + (busy_with_.empty() ? 0 : 1);
    if (in_hand >= budget_.max_queued)
      return "busy: " + std::to_string(in_hand) + " requests queued or computing (limit " + std::to_string(budget_.max_queued) +
             "); send it again later";
  }
  // The budget is checked on the case's windows before any grid is built; a case that does not even parse is
  // queued, and its computation answers REJECTED with the parser's reason.
  try {
    const auto c = rdv::parse_case(nlohmann::json::parse(r.case_json().to_string()), "case_json");
    const double points = rdv::grid_point_count(c);
    if (points > budget_.max_grid_points) {
      char text[160];
      std::snprintf(text, sizeof text, "the case asks for %.3g grid points, more than the budget of %.0f per request",
                    points, budget_.max_grid_points);
      return text;
    }
  } catch (const std::exception&) {
  }
  return "";
}

void RendezvousPlannerService::reject(const gnc::RendezvousRequest& r, const std::string& reason) {
  gnc::RendezvousStrategy s;
  s.request_id(r.request_id());
  s.status("REJECTED");
  s.reason(one_line(reason));
  s.miss_km(-1.0);
  on_result(s);
}

void RendezvousPlannerService::on_request(const gnc::RendezvousRequest& r) {
  ++rt_.counters().samples_in;
  if (const std::string why = admission_refusal(r); !why.empty()) {
    // Not remembered: a busy or malformed request may come again once it can be served.
    rt_.refusals().count(bus::kRendezvousRequest.name, why.rfind("busy", 0) == 0 ? "busy" : why.substr(0, 48));
    reject(r, why);
    return;
  }
  const std::string id = r.request_id().to_string();
  if (!seen_requests_.first_time(id)) return;  // a repeat: its strategy is on the durable topic
  held_.add(r);
  save_checkpoint();
  rt_.log().info("request " + id + " (" + std::to_string(r.case_json().size()) + " bytes of case)");
  {
    std::lock_guard lock(mutex_);
    pending_.push_back(r);
  }
  work_ready_.notify_one();
}

void RendezvousPlannerService::worker_loop() {
  const auto cancelled = [this] {
    std::lock_guard lock(mutex_);
    return stopping_ || runtime::shutdown_requested();
  };
  for (;;) {
    gnc::RendezvousRequest request;
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [this] { return stopping_ || !pending_.empty(); });
      if (stopping_) return;
      request = std::move(pending_.front());
      pending_.pop_front();
      busy_with_ = request.request_id().to_string();
    }
    rt_.post([this, id = request.request_id().to_string()] { on_started(id); });
    const SandboxResult run = run_sandboxed(request, plan_request, budget_.sandbox, cancelled);
    gnc::RendezvousStrategy s = run.strategy;
    if (run.outcome != SandboxResult::Outcome::kDone) {
      s = gnc::RendezvousStrategy();
      s.request_id(request.request_id());
      s.status("FAILED");
      s.reason(one_line(run.reason));
      s.miss_km(-1.0);
      s.compute_s(run.cpu_s);
    }
    {
      std::lock_guard lock(mutex_);
      busy_with_.clear();
    }
    if (run.outcome == SandboxResult::Outcome::kCancelled) return;  // shutting down: nothing more is published
    rt_.post([this, s] { on_result(s); });
  }
}

void RendezvousPlannerService::on_result(gnc::RendezvousStrategy s) {
  const std::string id = s.request_id().to_string();
  const std::string status = s.status().to_string();
  s.header(bus::make_header(kService, ++seq_, 0.0, 0));
  if (status == "OK") {
    ++rt_.counters().commands_accepted;
    rt_.log().info("request " + id + ": OK, F " + std::to_string(s.total_dv_mps()) + " m/s (" + s.method().to_string() +
              ", " + std::to_string(s.compute_s()) + " s)");
  } else {
    ++rt_.counters().commands_rejected;
    rt_.log().warn("request " + id + ": " + status + ": " + s.reason().to_string());
  }
  if (strategy_writer_->write(s)) {
    ++rt_.counters().samples_out;
    if (held_.answered(id)) save_checkpoint();  // after the write: a crash in between answers it twice, never not
    // Strategies stay available to late joiners for the newest requests only (the writer's instances are bounded).
    for (const auto& old_id : delivered_.finish(id)) {
      gnc::RendezvousStrategy key;
      key.request_id(old_id);
      if (!strategy_writer_->unregister(key)) rt_.log().warn("could not unregister the strategy of request " + old_id);
    }
  } else {
    ++rt_.counters().errors;
    rt_.log().error("request " + id + ": cannot write rendezvous/strategy");
  }
}

int RendezvousPlannerService::run() {
  rt_.log().info("domain " + std::to_string(rt_.bus().domain_id()) + ", waiting for rendezvous/request");
  runtime::ServiceRuntime::Loop loop;
  loop.detail = [this] {
    std::string busy;
    std::size_t queued = 0;
    {
      std::lock_guard lock(mutex_);
      busy = busy_with_;
      queued = pending_.size();
    }
    return busy.empty() ? std::string("idle") : "computing " + busy + (queued ? " (+" + std::to_string(queued) + " queued)" : "");
  };
  return rt_.run(loop);
}

}  // namespace gnc::services
