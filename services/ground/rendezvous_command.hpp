#pragma once
// `gnc-ground rendezvous --case FILE.json [--split ALPHA | --optimal [--cap-mps X]]`: sends rendezvous/request
// to gnc-rendezvous-planner and prints the strategy of that request id (a table, or its JSON with --json).
// Exit codes: 0 OK, 1 REJECTED/FAILED, 2 bad usage or unreadable file, 3 timeout or no planner.
#include <string>

#include "bus/security.hpp"

namespace CLI {
class App;
}

namespace gnc::ground {

struct RendezvousOptions {
  int domain = 0;
  std::string profiles;
  bus::BusSecurity security;
  bool json = false;
  double timeout_s = 300.0;
  std::string case_path;
  double split_alpha = -1.0;  // < 0: no split
  bool optimal = false;
  double cap_mps = 0.0;       // <= 0: the case's
  double cap_rev_mps = 0.0;   // <= 0: the case's
  std::string kappa;
  double min_alt_km = 0.0;    // with --min-alt-km: the floor (km; < 0: none)
  bool floor_given = false;
  std::string split_form;     // 11 | 15 | 16; empty: the case's / mode's
  int alpha_sweep = 0;        // > 0: also sweep alpha over N + 1 values
  std::string retarget;       // empty: open loop only; flown | linear
  std::string id;             // request id (default: generated)
};

// Adds the `rendezvous` subcommand's own options (the caller adds --domain/--json/--timeout-s).
CLI::App* add_rendezvous_subcommand(CLI::App& app, RendezvousOptions& options);
int run_rendezvous(const RendezvousOptions& options);

}  // namespace gnc::ground
