#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/exit_codes.h"

int main(int argc, char** argv) {
  CLI::App app{"hic-sim: scenario simulator for hybrid impedance control of robot manipulators"};
  app.set_version_flag("--version", hic::cli::version_line());
  app.require_subcommand(0, 1);
  app.footer(
      "Run `hic-sim SUBCOMMAND --help` for its options and examples; `hic-sim run` with no\n"
      "file runs the built-in peg-in-the-hole task. Exit status: 0 ok, 1 a check failed / traces\n"
      "differ / the run failed, 2 invalid input or usage, 3 I/O error.");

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
    // A bare `hic-sim` is a usage error, as for other multi-command tools: the usage goes to
    // stderr and the exit status is 2 (docs/scenario-format.md, "Command line").
    std::cerr << app.help() << "hic-sim: error: a subcommand is required\n";
    return hic::cli::kExitBadInput;
  }
  return exit_code;
}
