// gnc-rendezvous-planner: rendezvous strategies (seed 002, DESIGN §10) as a service, rendezvous/request →
// rendezvous/strategy.
#include <iostream>

#include "bus/bus.hpp"
#include "bus/service_options.hpp"
#include "bus/shutdown.hpp"
#include "rendezvous_planner_service.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-rendezvous-planner: rendezvous strategies (Kuzmak linear model, split, constrained optimum)",
               "gnc-rendezvous-planner"};
  bus::ServiceOptions common;
  bus::add_service_options(app, common);
  int exit_code = 0;
  if (!bus::parse_service_args(app, argc, argv, exit_code)) return exit_code;
  try {
    bus::install_shutdown_handlers();
    bus::Bus bus({common.domain_id, common.profiles_path, "gnc-rendezvous-planner"});
    services::RendezvousPlannerService service(bus);
    return service.run();
  } catch (const std::exception& e) {
    std::cerr << "gnc-rendezvous-planner: error: " << e.what() << '\n';
    return 2;
  }
}
