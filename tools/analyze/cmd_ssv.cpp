// `ssv --trajectory FILE`: both SSV metrics of a trajectory CSV (docs/design.md §6, §12).
#include <iostream>

#include "commands.hpp"
#include "ssv_output.hpp"
#include "thermal/ssv_batch.hpp"
#include "trajectory/csv.hpp"
#include "trajectory/sun_samples.hpp"

namespace gnc::analyze {

void add_ssv_command(CLI::App& app, GlobalOptions& global) {
  auto path = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("ssv", "Static-sun-vector metrics (rate and dwell tests) of a trajectory CSV");
  sub->add_option("--trajectory", *path, "Trajectory CSV (docs/design.md §12 header); only t, q, sun, sunlit are read")->required();
  sub->callback([&global, path] {
    const auto& thresholds = global.config().thermal;
    const auto traj = trajectory::read_csv_file(*path, trajectory::CsvColumns::kSsvOnly);
    const auto report = thermal::evaluate_ssv(trajectory::sun_samples(traj), thresholds);
    if (global.json) {
      nlohmann::json j = ssv_json(report, thresholds);
      j["trajectory"] = *path;
      j["samples"] = traj.size();
      print_json(j);
      return;
    }
    std::cout << "SSV screening of " << *path << " (" << traj.size() << " samples, " << traj.front().t_s << " .. "
              << traj.back().t_s << " s)\n";
    print_ssv(std::cout, report, thresholds);
  });
}

}  // namespace gnc::analyze
