#include "forge_rendezvous.hpp"

#include <chrono>
#include <condition_variable>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "bus/bus.hpp"
#include "bus/text.hpp"
#include "bus/topics.hpp"
#include "gnc_rendezvousPubSubTypes.h"

namespace gnc::test_tools {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Forged {
  std::string what;
  gnc::RendezvousRequest request;
};

// One request of the valid case per entry, each with one field wrong; the last ones are legal, at the bounds
// (their names start with "legal_").
std::vector<Forged> forged_requests(const std::string& case_text) {
  const auto base = [&](const std::string& what) {
    gnc::RendezvousRequest r;
    r.request_id("fz-rdv-" + what);
    r.case_json(case_text);
    r.split_alpha(-1.0);
    r.optimal(false);
    r.cap_mps(0.0);
    r.cap_rev_mps(0.0);
    r.alpha_sweep(0);
    return Forged{what, r};
  };
  std::vector<Forged> out;
  const auto add = [&](const std::string& what, auto change) {
    Forged f = base(what);
    change(f.request);
    out.push_back(f);
  };
  add("nan_split_alpha", [](auto& r) { r.split_alpha(kNaN); });
  add("split_alpha_2", [](auto& r) { r.split_alpha(2.0); });
  add("inf_cap", [](auto& r) { r.optimal(true), r.cap_mps(kInf); });
  add("nan_cap_rev", [](auto& r) { r.optimal(true), r.cap_rev_mps(kNaN); });
  add("cap_without_optimal", [](auto& r) { r.cap_mps(50.0); });
  add("split_and_optimal", [](auto& r) { r.optimal(true), r.split_alpha(0.5); });
  add("nan_floor", [](auto& r) { r.optimal(true), r.floor_given(true), r.min_alt_km(kNaN); });
  add("floor_without_optimal", [](auto& r) { r.floor_given(true), r.min_alt_km(300.0); });
  add("split_form_99", [](auto& r) { r.split_alpha(0.5), r.split_form("99"); });
  add("split_form_non_utf8", [](auto& r) { r.split_alpha(0.5), r.split_form("\xff\xfe"); });
  add("alpha_sweep_negative", [](auto& r) { r.split_alpha(0.5), r.alpha_sweep(-5); });
  add("alpha_sweep_2_31", [](auto& r) { r.split_alpha(0.5), r.alpha_sweep(std::numeric_limits<std::int32_t>::max()); });
  add("kappa_non_utf8", [](auto& r) { r.kappa("j2\xc3"); });
  add("kappa_garbage", [](auto& r) { r.kappa("warp"); });
  add("kappa_huge", [](auto& r) { r.kappa("1e308"); });
  add("case_non_utf8", [](auto& r) { r.case_json("{\"name\": \"\xff\xfe\"}"); });
  add("case_not_json", [](auto& r) { r.case_json("{\"name\": "); });
  add("case_array", [](auto& r) { r.case_json("[1, 2, 3]"); });
  add("case_empty", [](auto& r) { r.case_json(""); });
  add("id_non_utf8", [](auto& r) { r.request_id("fz-rdv-\xff\xc0"); });
  add("id_empty", [](auto& r) { r.request_id(""); });
  add("retarget_garbage", [](auto& r) { r.retarget("closed"); });
  add("retarget_non_utf8", [](auto& r) { r.retarget("\xfe\xff"); });
  // Legal, at the bounds: answered OK.
  add("legal_alpha_sweep_1000", [](auto& r) { r.split_alpha(0.5), r.alpha_sweep(1000); });
  add("legal_floor_off", [](auto& r) { r.optimal(true), r.floor_given(true), r.min_alt_km(-1.0); });
  add("legal_retarget_linear", [](auto& r) { r.retarget("linear"); });
  return out;
}

}  // namespace

int forge_rendezvous(const RendezvousForgery& o) {
  std::ifstream in(o.case_path);
  if (!in) throw std::runtime_error("cannot read the case " + o.case_path);
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<Forged> forged = forged_requests(text.str());

  bus::Bus bus({o.domain, o.profiles, "test-forger", o.security});
  std::mutex mutex;
  std::condition_variable answered;
  std::map<std::string, gnc::RendezvousStrategy> answers;  // by the request id's bytes
  bus::Reader<gnc::RendezvousStrategy, gnc::RendezvousStrategyPubSubType> strategies(
      bus, bus::kRendezvousStrategy, [&](const gnc::RendezvousStrategy& s, const auto&) {
        std::lock_guard lock(mutex);
        answers[s.request_id().to_string()] = s;
        answered.notify_all();
      });
  bus::Writer<gnc::RendezvousRequest, gnc::RendezvousRequestPubSubType> writer(bus, bus::kRendezvousRequest);
  const auto match_timeout = std::chrono::milliseconds(long(o.match_timeout_s * 1000));
  const auto until = Clock::now() + match_timeout;
  while (writer.matched() < 1 && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const bool matched = writer.matched() >= 1 && strategies.wait_for_writers(1, match_timeout);

  nlohmann::json results = nlohmann::json::array();
  long unanswered = 0;
  for (const auto& f : forged) {
    const std::string id = f.request.request_id().to_string();
    const auto t0 = Clock::now();
    const bool written = writer.write(f.request);
    std::unique_lock lock(mutex);
    const bool got = written && answered.wait_for(lock, std::chrono::duration<double>(o.answer_wait_s),
                                                   [&] { return answers.count(id) != 0; });
    nlohmann::json row = {{"what", f.what}, {"written", written}, {"answered", got}};
    if (got) {
      const auto& s = answers.at(id);
      row["status"] = s.status().to_string();
      row["reason"] = bus::printable(s.reason().to_string());
      row["after_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
    } else {
      ++unanswered;
    }
    results.push_back(row);
  }
  std::cout << nlohmann::json{{"mode", "rendezvous"}, {"matched", matched}, {"sent", forged.size()},
                              {"unanswered", unanswered}, {"requests", results}}
                   .dump()
            << std::endl;
  return 0;
}

}  // namespace gnc::test_tools
