#pragma once
// `gnc-analyze rendezvous --case FILE.json [--split ALPHA] [--optimal [--cap-mps X]] [--json]` (docs/design.md §12):
// rendezvous strategies of seed 002 over gnc_rendezvous — solve at given points or search windows, split the
// first maneuver, or the Ipopt constrained optimum, each validated by nonlinear propagation.
#include <CLI/CLI.hpp>

namespace gnc::analyze {

// Registers the subcommand. It reads `--json` from the subcommand or the parent app when either defines it
// (main() adds `--json` to every subcommand).
void add_rendezvous_command(CLI::App& app);

}  // namespace gnc::analyze
