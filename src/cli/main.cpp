#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "hic/version.h"

int main(int argc, char** argv) {
  CLI::App app{"hic-sim: scenario simulator for hybrid impedance control of robot manipulators"};
  app.set_version_flag("--version", std::string("hic-sim ") + hic::kVersion);
  app.require_subcommand(0, 1);

  int exit_code = hic::cli::kExitOk;
  hic::cli::setup_validate(app, exit_code);
  hic::cli::setup_check_duality(app, exit_code);
  hic::cli::setup_run(app, exit_code);
  hic::cli::setup_diff(app, exit_code);
  hic::cli::setup_analyze(app, exit_code);
  hic::cli::setup_plot(app, exit_code);
  hic::cli::setup_sweep(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? hic::cli::kExitOk : hic::cli::kExitBadInput;
  }
  if (app.get_subcommands().empty()) {
    // `hic-sim` with no subcommand runs the built-in default scenario, like `hic-sim run`.
    CLI::App* run = app.get_subcommand("run");
    try {
      run->parse(std::vector<std::string>{});
    } catch (const CLI::ParseError& e) {
      return app.exit(e) == 0 ? hic::cli::kExitOk : hic::cli::kExitBadInput;
    }
  }
  return exit_code;
}
