#pragma once
// `gnc-ground history --recording FILE`: every ground command of a flight recording (docs/recording.md) with who
// sent it, when, and its whole ack lifecycle from every service that answered -- what a `watch` that was not
// running at the time never saw. Read from the recording (SQLite and Fast CDR, no participant).
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "recording/recording.hpp"

namespace gnc::ground {

struct HistoryOptions {
  std::string recording;
  std::string command_id;  // only this command (empty: all)
  bool json = false;
};

// One command as the recording holds it: the first send (later sends of the same id are counted, they are
// ignored by the services as duplicates), then each ack in the order received.
struct CommandHistory {
  std::string command_id, kind, sender;
  // The ground has no sim clock (a command's own stamp is 0): the sim time is that of its first ack, when a
  // service received it; NaN without any ack.
  double received_t_s = std::numeric_limits<double>::quiet_NaN();
  std::int64_t sent_receive_time_ns = 0;
  int sends = 0;  // 0: the command itself was not recorded (sent before the recorder ran or had matched its writer)
  nlohmann::json command;              // the command's fields
  std::vector<nlohmann::json> acks;    // {t_s, service, state, reason}
};

std::vector<CommandHistory> command_history(recording::Reader& recording);

// Returns the exit code: 0, 2 for a file that is not a recording or an unknown --id.
int print_history(const HistoryOptions& options);

}  // namespace gnc::ground
