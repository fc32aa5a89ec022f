#pragma once
// A command from the console's page (POST /api/command, docs/console.md) checked and turned into the ground/command
// sample the ground tool would send. What the bus cannot carry (an unknown kind, text beyond an IDL bound, a
// number out of range, an attitude the grammar refuses) is refused here with the reason; whether the command makes
// sense now is the services' judgement, returned in their acks.
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "gnc_ground.h"

namespace gnc::console {

struct CommandRequestError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Kinds: hold {attitude?}, abort, maneuver {to, algorithm?, duration_min, start?, accept_ssv?}, ack_alarm {alarm_id |
// all: true}. Throws CommandRequestError naming the field. The header is left to the sender.
gnc::GroundCommand command_from_request(const nlohmann::json& request, const std::string& command_id);

}  // namespace gnc::console
