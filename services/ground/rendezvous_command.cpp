#include "rendezvous_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bus/bus.hpp"
#include "bus/convert.hpp"
#include "runtime/shutdown.hpp"
#include "runtime/topology.hpp"
#include "bus/topics.hpp"
#include "ground_format/format.hpp"
#include "ground_client.hpp"
#include "gnc_rendezvousPubSubTypes.h"

namespace gnc::ground {
namespace {

constexpr std::size_t kCaseJsonBound = 16384;

std::string fixed3(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

nlohmann::json fields_json(const gnc::RendezvousStrategy& s) {
  nlohmann::json maneuvers = nlohmann::json::array();
  for (const auto& m : s.maneuvers()) {
    maneuvers.push_back({{"psi_rad", m.psi_rad()}, {"T_mps", m.T_mps()}, {"N_mps", m.N_mps()}, {"W_mps", m.W_mps()}});
  }
  return {{"request_id", text(s.request_id())},
          {"status", text(s.status())},
          {"reason", text(s.reason())},
          {"method", text(s.method())},
          {"kappa", s.kappa()},
          {"total_dv_mps", s.total_dv_mps()},
          {"max_burn_mps", s.max_burn_mps()},
          {"residual_mps", s.residual_mps()},
          {"miss_km", s.miss_km()},
          {"lower_bound_mps", s.lower_bound_mps()},
          {"compute_s", s.compute_s()},
          {"maneuver_count", s.maneuver_count()},
          {"maneuvers", maneuvers}};
}

void print_json(const gnc::RendezvousStrategy& s) {
  const std::string status = text(s.status());
  if (status == "OK" && s.result_json().size() > 0) {
    nlohmann::json j = nlohmann::json::parse(s.result_json().to_string(), nullptr, false);
    if (!j.is_discarded()) {
      j["status"] = status;
      j["compute_s"] = s.compute_s();
      std::cout << j.dump() << std::endl;
      return;
    }
  }
  std::cout << fields_json(s).dump() << std::endl;
}

// The finite-burn summary from the result's JSON (gnc-analyze rendezvous prints the per-burn table).
void print_finite_burns(const gnc::RendezvousStrategy& s) {
  const nlohmann::json j = nlohmann::json::parse(s.result_json().to_string(), nullptr, false);
  if (j.is_discarded() || !j.contains("finite_burns")) return;
  const auto& f = j["finite_burns"];
  if (f.contains("error")) {
    std::cout << "  finite burns              not planned: " << f["error"].get<std::string>() << '\n';
    return;
  }
  std::cout << "  finite burns              F " << fixed3(f["total_dv_mps"].get<double>()) << " m/s (loss "
            << fixed3(f["loss_mps"].get<double>()) << " m/s" << (f["solved"].get<bool>() ? "" : ", NOT SOLVED")
            << "), longest burn " << fixed3(f["longest_burn_s"].get<double>()) << " s\n";
  if (f.contains("flown_corrected")) {
    std::cout << "  open-loop miss, burns     " << fixed3(f["flown_corrected"]["miss_distance_m"].get<double>() / 1e3)
              << " km\n";
  }
  if (f.contains("retarget_error")) {
    std::cout << "  re-targeted flight        not flown: " << f["retarget_error"].get<std::string>() << '\n';
  }
  if (f.contains("retargeted")) {
    const auto& r = f["retargeted"];
    std::cout << "  re-targeted miss (" << r["predictor"].get<std::string>() << ")   "
              << fixed3(r["miss_distance_m"].get<double>()) << " m, relative speed "
              << fixed3(r["relative_speed_mps"].get<double>()) << " m/s, F " << fixed3(r["total_dv_mps"].get<double>())
              << " m/s (" << fixed3(r["dv_increase_percent"].get<double>()) << " % over the burns' plan)\n";
  }
}

void print_alpha_sweep(const gnc::RendezvousStrategy& s) {
  const nlohmann::json j = nlohmann::json::parse(s.result_json().to_string(), nullptr, false);
  if (j.is_discarded() || !j.contains("alpha_sweep")) return;
  std::cout << "\nAlpha sweep (form " << j["alpha_sweep"]["form"].get<std::string>() << ")\n";
  std::printf("%8s %18s %18s %10s\n", "alpha", "first part (m/s)", "second part (m/s)", "F (m/s)");
  for (const auto& p : j["alpha_sweep"]["points"]) {
    std::printf("%8.3f %18.3f %18.3f %10.3f\n", p["alpha"].get<double>(), p["first_part_mps"].get<double>(),
                p["second_part_mps"].get<double>(), p["total_dv_mps"].get<double>());
  }
  std::fflush(stdout);
}

void print_table(const gnc::RendezvousStrategy& s) {
  const std::string status = text(s.status());
  std::cout << "Rendezvous strategy " << text(s.request_id()) << ": " << status << '\n';
  if (status != "OK") {
    std::cout << "  reason                    " << text(s.reason()) << '\n';
    return;
  }
  std::cout << "  method                    " << text(s.method()) << '\n'
            << "  kappa (J2 factor)         " << s.kappa() << '\n'
            << "  total dv F (seed eq. 3)   " << fixed3(s.total_dv_mps()) << " m/s\n"
            << "  largest burn              " << fixed3(s.max_burn_mps()) << " m/s\n"
            << "  lower bound               " << fixed3(s.lower_bound_mps()) << " m/s\n"
            << "  equation residual         " << s.residual_mps() << " m/s (max row)\n";
  if (s.miss_km() >= 0.0) std::cout << "  open-loop miss            " << fixed3(s.miss_km()) << " km\n";
  print_finite_burns(s);
  std::cout << "  computed in               " << fixed3(s.compute_s()) << " s\n";
  if (s.reason().size() > 0) std::cout << "  note                      " << text(s.reason()) << '\n';
  std::cout << '\n';
  std::printf("%4s %10s %10s %10s %10s %10s\n", "#", "psi (rad)", "T (m/s)", "N (m/s)", "W (m/s)", "|dv| (m/s)");
  int i = 0;
  for (const auto& m : s.maneuvers()) {
    const double dv = std::sqrt(m.T_mps() * m.T_mps() + m.N_mps() * m.N_mps() + m.W_mps() * m.W_mps());
    std::printf("%4d %10.3f %10.3f %10.3f %10.3f %10.3f\n", ++i, m.psi_rad(), m.T_mps(), m.N_mps(), m.W_mps(), dv);
  }
  std::fflush(stdout);
  if (s.maneuver_count() > s.maneuvers().size()) {
    std::cout << "  (" << s.maneuver_count() << " maneuvers in all: see --json)\n";
  }
  print_alpha_sweep(s);
}

}  // namespace

CLI::App* add_rendezvous_subcommand(CLI::App& app, RendezvousOptions& o) {
  auto* sub = app.add_subcommand("rendezvous", "Plan a rendezvous case with gnc-rendezvous-planner (seed 002)");
  sub->add_option("--case", o.case_path, "Rendezvous case file (JSON, docs/rendezvous-case-format.md)")->required();
  auto* split = sub->add_option("--split", o.split_alpha, "Split the first maneuver with weight alpha")
                    ->check(CLI::Range(0.0, 1.0));
  auto* optimal = sub->add_flag("--optimal", o.optimal, "Constrained optimum over the case's grid");
  split->excludes(optimal);
  sub->add_option("--cap-mps", o.cap_mps, "Cap on each burn for --optimal (m/s)")->check(CLI::Range(1e-6, 1e5))->needs(optimal);
  sub->add_option("--cap-rev-mps", o.cap_rev_mps, "Cap on each revolution's total for --optimal (m/s)")
      ->check(CLI::Range(1e-6, 1e5))
      ->needs(optimal);
  sub->add_option("--min-alt-km", o.min_alt_km,
                  "Lowest chaser altitude for --optimal (km; overrides the case's optimum.min_altitude_km, -1: none)")
      ->check(CLI::Range(-1.0, 1e5))
      ->needs(optimal)
      ->each([&o](const std::string&) { o.floor_given = true; });
  sub->add_option("--split-form", o.split_form, "Weight-matrix form: 11 (coplanar), 15 or 16 (non-coplanar)")
      ->check(CLI::IsMember({"11", "15", "16"}));
  sub->add_option("--alpha-sweep", o.alpha_sweep, "Also sweep alpha over N+1 values in [0, 1] (seed Figs 1-3)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--kappa", o.kappa, "J2 factor: zero, j2, fitted or a value (overrides the case)");
  sub->add_option("--retarget", o.retarget,
                  "Also fly the finite burns re-targeted before each burn: flown (predictor-corrector through the "
                  "nonlinear flight) or linear; docs/rendezvous.md, \"Re-targeting\"")
      ->check(CLI::IsMember({"flown", "linear"}))
      ->expected(0, 1)
      ->default_str("flown");
  sub->add_option("--id", o.id, "Request id (default: generated)");
  return sub;
}

int run_rendezvous(const RendezvousOptions& o) {
  std::string text;
  {
    std::ifstream in(o.case_path);
    std::ostringstream buf;
    if (in) buf << in.rdbuf();
    if (!in || in.bad()) {
      std::cerr << "gnc-ground: error: " << o.case_path << ": cannot read the case file\n";
      return 2;
    }
    text = buf.str();
  }
  if (text.size() > kCaseJsonBound) {
    std::cerr << "gnc-ground: error: " << o.case_path << ": " << text.size() << " bytes, more than the 16384 a request carries\n";
    return 2;
  }
  if (o.kappa.size() > 16) {
    std::cerr << "gnc-ground: error: --kappa longer than 16 characters\n";
    return 2;
  }
  const std::string id = o.id.empty() ? GroundClient::new_command_id("rdv") : o.id;
  if (id.size() > 48) {
    std::cerr << "gnc-ground: error: --id longer than 48 characters\n";
    return 2;
  }

  bus::Bus bus({o.domain, o.profiles, "gnc-ground", o.security});
  std::mutex mutex;
  std::optional<gnc::RendezvousStrategy> result;
  bus::Reader<gnc::RendezvousStrategy, gnc::RendezvousStrategyPubSubType> reader(
      bus, bus::kRendezvousStrategy, [&](const gnc::RendezvousStrategy& s, const auto&) {
        if (s.request_id().to_string() != id) return;
        std::lock_guard lock(mutex);
        if (!result) result = s;
      });
  bus::Writer<gnc::RendezvousRequest, gnc::RendezvousRequestPubSubType> writer(bus, bus::kRendezvousRequest);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout_s);
  const auto left = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  };
  if (!writer.wait_for_readers(1, left())) {
    std::cerr << "gnc-ground: timeout: no gnc-rendezvous-planner on domain " << o.domain << '\n';
    return 3;
  }
  // The request is volatile: written before the planner's reader matched, it is lost for the planner even if
  // another reader (the recorder) had matched. Wait for the planner itself (secured: by name), bounded.
  std::set<std::string> planners{"gnc-rendezvous-planner"}, observers;
  try {
    const auto topology = runtime::load_topology(runtime::default_topology_path());
    planners = topology.services_reading(std::string(bus::kRendezvousRequest.name));
    observers = topology.observers_reading(std::string(bus::kRendezvousRequest.name));
  } catch (const std::exception&) {
  }
  bus::wait_for_named_readers(bus, writer, planners, observers, std::chrono::milliseconds(3000),
                              std::min(left(), std::chrono::milliseconds(8000)));
  // The planner's strategy writer matches our reader at about the same time (discovery is not instant).
  reader.wait_for_writers(1, std::min(left(), std::chrono::milliseconds(2000)));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));

  gnc::RendezvousRequest r;
  r.header(bus::make_header("gnc-ground", 1, 0.0, 0));
  r.request_id(id);
  r.case_json(text);
  r.split_alpha(o.split_alpha);
  r.optimal(o.optimal);
  r.cap_mps(o.cap_mps);
  r.cap_rev_mps(o.cap_rev_mps);
  r.kappa(o.kappa);
  r.floor_given(o.floor_given);
  r.min_alt_km(o.min_alt_km);
  r.split_form(o.split_form);
  r.alpha_sweep(o.alpha_sweep);
  r.retarget(o.retarget);
  if (!writer.write(r)) {
    std::cerr << "gnc-ground: error: cannot write rendezvous/request\n";
    return 3;
  }
  while (!runtime::shutdown_requested()) {
    {
      std::lock_guard lock(mutex);
      if (result) break;
    }
    if (left().count() <= 0) {
      std::cerr << "gnc-ground: timeout: no strategy for request " << id << " within " << o.timeout_s << " s\n";
      return 3;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::optional<gnc::RendezvousStrategy> s;
  {
    std::lock_guard lock(mutex);
    s = result;
  }
  if (!s) return 3;  // interrupted
  if (o.json) print_json(*s);
  else print_table(*s);
  return s->status().to_string() == "OK" ? 0 : 1;
}

}  // namespace gnc::ground
