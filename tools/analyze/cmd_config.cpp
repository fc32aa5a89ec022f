#include <iostream>

#include "commands.hpp"

namespace gnc::analyze {

void add_config_command(CLI::App& app, GlobalOptions& global) {
  CLI::App* sub = app.add_subcommand("config", "Load, validate and print the mission parameters (docs/design.md §5)");
  sub->callback([&global] { print_json(config::to_json(global.config())); });
}

}  // namespace gnc::analyze
