#pragma once
// gnc-analyze subcommands; each registers its options and its callback.
#include <CLI/CLI.hpp>

#include "options.hpp"

namespace gnc::analyze {

void add_config_command(CLI::App& app, GlobalOptions& global);
void add_ephemeris_command(CLI::App& app, GlobalOptions& global);
void add_beta_year_command(CLI::App& app, GlobalOptions& global);
void add_eclipse_curve_command(CLI::App& app, GlobalOptions& global);
void add_ssv_command(CLI::App& app, GlobalOptions& global);
void add_screen_hold_command(CLI::App& app, GlobalOptions& global);
void add_plan_command(CLI::App& app, GlobalOptions& global);
void add_beta_sweep_command(CLI::App& app, GlobalOptions& global);
void add_montecarlo_command(CLI::App& app, GlobalOptions& global);
void add_export_command(CLI::App& app, GlobalOptions& global);

}  // namespace gnc::analyze
