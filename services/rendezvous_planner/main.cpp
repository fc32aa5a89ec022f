// gnc-rendezvous-planner: rendezvous strategies (seed 002) as a service, rendezvous/request → rendezvous/strategy.
#include "rendezvous_planner_service.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-rendezvous-planner: rendezvous strategies (Kuzmak linear model, split, constrained optimum)",
               "gnc-rendezvous-planner"};
  runtime::ServiceOptions common;
  runtime::add_service_options(app, common);
  return runtime::service_main(app, argc, argv, "gnc-rendezvous-planner", common, [&](bus::Bus& bus, const config::IssConfig&) {
    runtime::ServiceRuntime rt(bus, "gnc-rendezvous-planner", common);
    services::RendezvousPlannerService service(rt);
    return service.run();
  });
}
