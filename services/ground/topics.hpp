#pragma once
// `gnc-ground topics`: what is on the bus now -- each topic of the topology with its type, how many writers are
// matched and which participants they belong to, and the samples per wall second heard while listening.
#include <string>

#include "bus/security.hpp"

namespace gnc::ground {

struct TopicsOptions {
  int domain = 0;
  std::string profiles;
  bus::BusSecurity security;
  bool json = false;
  double listen_s = 3.0;
};

// Returns the exit code: 0, or 3 when no topic had a writer (nothing runs on the domain).
int list_topics(const TopicsOptions& options);

}  // namespace gnc::ground
