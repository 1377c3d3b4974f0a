// Placeholder until the subcommand is built (see its issue).
#include <iostream>

#include "cli/commands.h"
#include "cli/exit_codes.h"

namespace hic::cli {

void setup_validate(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("validate", "(not yet available)");
  sub->callback([&exit_code]() {
    std::cerr << "hic-sim: 'validate' is not available yet\n";
    exit_code = kExitFailed;
  });
}

}  // namespace hic::cli
