#pragma once
// A console that starts on a running graph (a restart, or opened late) gets back what the flight recording holds
// (docs/recording.md): the command history with every ack and sender, the alarms, the current plan and the SSV
// chart from the start of the run -- not only what the bus still keeps in its durable histories.
#include <cstddef>
#include <string>

#include "console/console_model.hpp"

namespace gnc::services {

struct RestoredCounts {
  std::size_t commands = 0, acks = 0, alarms = 0, plans = 0, attitudes = 0, statuses = 0;
};

// Feeds `model` with the recorded samples, in the order they were received. Throws recording::RecordingError for a
// file that is not a recording.
RestoredCounts restore_from_recording(console::ConsoleModel& model, const std::string& path);

}  // namespace gnc::services
