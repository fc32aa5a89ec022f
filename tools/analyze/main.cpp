// gnc-analyze: offline analyses over the iss-gnc models (docs/design.md §12). Exit codes: 0 success, 2 bad input.
#include <iostream>

#include "cli/subcommand_hint.hpp"
#include "cli_error.hpp"
#include "cmd_rendezvous.hpp"
#include "commands.hpp"
#include "config/iss_config.hpp"
#include "mpi_batch.hpp"
#include "trajectory/csv.hpp"

namespace {

// One line on stderr; inside an MPI job (--mpi) the line names the rank and the whole job ends with the code, so no
// other rank is left waiting for this one.
int fail(int exit_code, const char* kind, const std::exception& e) {
  std::cerr << gnc::analyze::error_prefix() << kind << e.what() << std::endl;
  gnc::analyze::abort_batch(exit_code);
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gnc::analyze;
  CLI::App app{"gnc-analyze: offline ISS ephemeris, SSV thermal screening and planning analyses (no DDS)", "gnc-analyze"};
  app.require_subcommand(1);
  GlobalOptions global;
  app.add_option("--config", global.config_path, "Mission parameter file (JSON)")->capture_default_str();
  app.add_flag("--json", global.json, "Print one JSON object instead of tables");
  add_config_command(app, global);
  add_ephemeris_command(app, global);
  add_beta_year_command(app, global);
  add_eclipse_curve_command(app, global);
  add_ssv_command(app, global);
  add_screen_hold_command(app, global);
  add_plan_command(app, global);
  add_beta_sweep_command(app, global);
  add_montecarlo_command(app, global);
  add_export_command(app, global);
  add_rendezvous_command(app);
  // Subcommands accept --json too (after the subcommand name), so contracts like `ssv --trajectory F --json` work.
  for (CLI::App* sub : app.get_subcommands({})) sub->add_flag("--json", global.json, "Print one JSON object instead of tables");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const auto unknown = gnc::cli::unknown_subcommand(app, std::vector<std::string>(argv + 1, argv + argc));
    std::cerr << "gnc-analyze: error: " << (unknown ? *unknown : std::string(e.what())) << " (see --help)\n";
    return 2;
  } catch (const InputError& e) {
    return fail(2, "error: ", e);
  } catch (const gnc::trajectory::CsvError& e) {
    return fail(2, "error: ", e);
  } catch (const gnc::config::ConfigError& e) {
    return fail(2, "error: ", e);
  } catch (const std::invalid_argument& e) {
    return fail(2, "error: ", e);
  } catch (const std::exception& e) {
    return fail(1, "internal error: ", e);
  }
  return 0;
}
