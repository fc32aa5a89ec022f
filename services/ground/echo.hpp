#pragma once
// `gnc-ground echo TOPIC`: print any topic's samples as they arrive (one line or one JSON object each).
#include <string>

#include "bus/security.hpp"

namespace gnc::ground {

struct EchoOptions {
  int domain = 0;
  std::string profiles;
  bus::BusSecurity security;
  bool json = false;
  std::string topic;
  long count = 0;          // stop after this many samples (0: no limit)
  double duration_s = 0;   // stop after this many wall seconds (0: no limit)
};

// Returns the exit code: 0, or 2 for an unknown topic (the message lists the known ones).
int echo_topic(const EchoOptions& options);

}  // namespace gnc::ground
