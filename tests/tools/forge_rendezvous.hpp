#pragma once
// gnc-test-forger rendezvous: hostile rendezvous/request samples through the wire type, one thing wrong in each,
// sent one at a time to gnc-rendezvous-planner; prints one JSON line with every request's answer (status, reason).
#include <string>

#include "bus/security.hpp"

namespace gnc::test_tools {

struct RendezvousForgery {
  int domain = 0;
  std::string profiles;
  bus::BusSecurity security;
  std::string case_path;          // a valid case file: each forged request breaks one field of a request of it
  double match_timeout_s = 20.0;  // for the planner to match
  double answer_wait_s = 30.0;    // per request
};

int forge_rendezvous(const RendezvousForgery& o);

}  // namespace gnc::test_tools
