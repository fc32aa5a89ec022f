// gnc-rendezvous-planner: rendezvous strategies (seed 002) as a service, rendezvous/request → rendezvous/strategy.
#include "rendezvous_planner_service.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-rendezvous-planner: rendezvous strategies (Kuzmak linear model, split, constrained optimum)",
               "gnc-rendezvous-planner"};
  runtime::ServiceOptions common;
  runtime::add_service_options(app, common);
  services::RequestBudget budget;
  app.add_option("--max-request-points", budget.max_grid_points,
                 "Grid points one request may ask for (search candidates plus optimum grid); beyond: REJECTED")
      ->check(CLI::Range(1.0, 1e9))
      ->capture_default_str();
  app.add_option("--max-request-cpu-s", budget.sandbox.cpu_s, "CPU seconds one request may use; beyond: FAILED")
      ->check(CLI::Range(1.0, 86400.0))
      ->capture_default_str();
  app.add_option("--max-queued-requests", budget.max_queued, "Requests queued or computing at once; beyond: REJECTED busy")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  return runtime::service_main(app, argc, argv, "gnc-rendezvous-planner", common, [&](bus::Bus& bus, const config::IssConfig&) {
    runtime::ServiceRuntime rt(bus, "gnc-rendezvous-planner", common);
    services::RendezvousPlannerService service(rt, budget);
    return service.run();
  });
}
