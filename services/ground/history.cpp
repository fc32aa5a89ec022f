#include "history.hpp"

#include <cmath>
#include <iostream>
#include <map>

#include "bus/topics.hpp"
#include "ground_format/format.hpp"
#include "gnc_ground.h"
#include "recording/cdr_decode.hpp"

namespace gnc::ground {
namespace {

nlohmann::json as_json(const CommandHistory& h) {
  return {{"command_id", h.command_id}, {"kind", h.kind}, {"sender", h.sender}, {"received_t_s", std::isnan(h.received_t_s) ? nlohmann::json() : nlohmann::json(h.received_t_s)},
          {"sent_utc", h.sends ? iso_utc(h.sent_receive_time_ns) : ""}, {"sends", h.sends}, {"command", h.command},
          {"acks", h.acks}};
}

void print_text(const CommandHistory& h) {
  if (h.sends == 0) {
    std::cout << "[t=       ?   ] " << h.command_id << "  (the command itself is not in the recording: sent before the recorder ran or had matched its writer; its acks are)\n";
  } else {
    std::cout << (std::isnan(h.received_t_s) ? std::string("[t=      ---  ]") : stamp(h.received_t_s)) << " " << h.command_id << "  " << h.kind << "  from " << (h.sender.empty() ? "?" : h.sender)
              << " at " << iso_utc(h.sent_receive_time_ns) << (h.sends > 1 ? "  (sent " + std::to_string(h.sends) + " times)" : "")
              << "\n";
  }
  for (const auto& a : h.acks) {
    std::cout << "    " << stamp(a["t_s"].get<double>()) << " " << a["state"].get<std::string>() << "  (" << a["service"].get<std::string>()
              << ")";
    if (!a["reason"].get<std::string>().empty()) std::cout << ": " << a["reason"].get<std::string>();
    std::cout << "\n";
  }
}

}  // namespace

std::vector<CommandHistory> command_history(recording::Reader& rec) {
  std::vector<CommandHistory> out;
  std::map<std::string, std::size_t> index;
  const auto entry = [&](const std::string& id) -> CommandHistory& {
    const auto [it, inserted] = index.try_emplace(id, out.size());
    if (inserted) {
      out.emplace_back();
      out.back().command_id = id;
    }
    return out[it->second];
  };
  // Commands and acks in the order the recorder received them, so a lifecycle reads top to bottom.
  rec.for_each("", [&](const recording::Message& m) {
    if (m.topic == bus::kGroundCommand.name) {
      const auto c = recording::decode_cdr<gnc::GroundCommand>(m.data);
      auto& h = entry(text(c.command_id()));
      if (h.sends++ == 0) {
        h.kind = command_kind_name(c.kind());
        h.sender = m.writer_participant;
        h.sent_receive_time_ns = m.receive_time_ns;
        h.command = to_json(c);
        h.command.erase("event");
      }
    } else if (m.topic == bus::kGroundAck.name) {
      const auto a = recording::decode_cdr<gnc::CommandAck>(m.data);
      auto& h = entry(text(a.command_id()));
      if (h.acks.empty()) h.received_t_s = a.header().stamp().t_s();
      h.acks.push_back({{"t_s", a.header().stamp().t_s()}, {"service", text(a.header().source())},
                                                 {"state", ack_state_name(a.state())}, {"reason", text(a.reason())}});
    }
  });
  return out;
}

int print_history(const HistoryOptions& o) {
  std::vector<CommandHistory> all;
  try {
    recording::Reader rec(o.recording);
    all = command_history(rec);
  } catch (const recording::RecordingError& e) {
    std::cerr << "gnc-ground: error: " << e.what() << '\n';
    return 2;
  }
  std::size_t shown = 0;
  for (const auto& h : all) {
    if (!o.command_id.empty() && h.command_id != o.command_id) continue;
    ++shown;
    if (o.json) std::cout << as_json(h).dump() << '\n';
    else print_text(h);
  }
  if (!o.command_id.empty() && shown == 0) {
    std::cerr << "gnc-ground: error: no command '" << o.command_id << "' in " << o.recording << " (" << all.size() << " commands recorded)\n";
    return 2;
  }
  if (!o.json && shown == 0) std::cout << "no ground command in " << o.recording << "\n";
  return 0;
}

}  // namespace gnc::ground
