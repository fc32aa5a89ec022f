// `export --recording FILE [--maneuver ID] --out CSV`: the trajectory a flight recording says was flown, as the
// trajectory CSV that `ssv` screens (docs/recording.md); `--list` names what the recording holds instead.
#include <iostream>

#include "cli_error.hpp"
#include "commands.hpp"
#include "recording/flown_trajectory.hpp"
#include "ssv_output.hpp"
#include "trajectory/csv.hpp"

namespace gnc::analyze {
namespace {

struct ExportArgs {
  std::string recording, maneuver, out;
  bool list = false;
};

recording::Reader open(const std::string& path) {
  try {
    return recording::Reader(path);
  } catch (const recording::RecordingError& e) {
    throw InputError(e.what());
  }
}

void list(GlobalOptions& global, const ExportArgs& a) {
  auto rec = open(a.recording);
  const auto topics = rec.topics();
  const auto maneuvers = recording::flown_command_ids(rec);
  const auto meta = rec.metadata();
  if (global.json) {
    nlohmann::json j{{"recording", a.recording}, {"metadata", meta}, {"maneuvers", maneuvers}, {"topics", nlohmann::json::array()}};
    for (const auto& t : topics)
      j["topics"].push_back({{"name", t.name}, {"type", t.type}, {"messages", t.messages},
                             {"first_sim_time_s", t.first_sim_time_s}, {"last_sim_time_s", t.last_sim_time_s}});
    print_json(j);
    return;
  }
  std::cout << "recording " << a.recording << " (samples missed by the recorder: " << (meta.count("samples_missed") ? meta.at("samples_missed") : "0") << ")\n";
  for (const auto& t : topics)
    std::cout << "  " << t.name << "  " << t.type << "  " << t.messages << " samples, sim t " << t.first_sim_time_s << " .. "
              << t.last_sim_time_s << " s\n";
  std::cout << "maneuvers flown:";
  for (const auto& m : maneuvers) std::cout << ' ' << m;
  std::cout << (maneuvers.empty() ? " none\n" : "\n");
}

void run(GlobalOptions& global, const ExportArgs& a) {
  if (a.list) return list(global, a);
  if (a.out.empty()) throw InputError("export needs --out FILE (or --list)");
  auto rec = open(a.recording);
  const auto flown = recording::flown_trajectory(rec, a.maneuver);
  trajectory::write_csv_file(a.out, flown.samples);
  const nlohmann::json j{{"recording", a.recording}, {"maneuver", a.maneuver}, {"out", a.out}, {"samples", flown.samples.size()},
                         {"first_tick", flown.first_tick}, {"last_tick", flown.last_tick}, {"missing_ticks", flown.missing_ticks},
                         {"t_start_s", flown.samples.front().t_s}, {"t_end_s", flown.samples.back().t_s}};
  if (global.json) return print_json(j);
  std::cout << "wrote " << a.out << ": " << flown.samples.size() << " samples, ticks " << flown.first_tick << " .. " << flown.last_tick
            << " (" << flown.missing_ticks << " missing), t " << flown.samples.front().t_s << " .. " << flown.samples.back().t_s << " s\n";
}

}  // namespace

void add_export_command(CLI::App& app, GlobalOptions& global) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* sub = app.add_subcommand("export", "The flown trajectory of a flight recording (gnc-record) as a trajectory CSV");
  sub->add_option("--recording", a->recording, "Recording file written by gnc-record (docs/recording.md)")->required();
  sub->add_option("--maneuver", a->maneuver, "Command id of the maneuver to export (default: every recorded tick)");
  sub->add_option("--out", a->out, "Trajectory CSV to write (docs/design.md §12 header)");
  sub->add_flag("--list", a->list, "Print the recording's topics, sample counts and maneuvers instead");
  sub->callback([&global, a] { run(global, *a); });
}

}  // namespace gnc::analyze
