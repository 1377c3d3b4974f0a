// hic-sim validate SCENARIO.json...: checks each file against the scenario schema and the
// loader's rules (io/scenario_loader.h, docs/scenario-format.md).
#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/guarded.h"
#include "io/scenario_loader.h"

namespace hic::cli {

namespace {

struct ValidateOptions {
  std::vector<std::string> files;
};

// Every file is checked, even after a bad one, so that one run lists every problem.
int run_validate(const ValidateOptions& options) {
  int worst = kExitOk;
  for (const auto& file : options.files) {
    const int code = guarded([&] {
      io::load_scenario(file);
      std::cout << "ok " << file << '\n';
      return kExitOk;
    });
    worst = std::max(worst, code);
  }
  return worst;
}

constexpr const char* kFooter =
    R"(Checks each file against the scenario schema (embedded in hic-sim) and the loader's
rules: types, unknown keys, impedances, expressions, axis counts, stage names,
transition targets. Prints "ok FILE" per valid file; errors name the file, the JSON
pointer and, inside an expression, the column. See docs/scenario-format.md.

Examples:
  hic-sim validate scenarios/fig5_resistive_position.json
  hic-sim validate scenarios/*.json

Exit status: 0 every file valid, 2 any file unreadable or invalid.)";

}  // namespace

void setup_validate(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand("validate", "Check scenario files without running them");
  sub->footer(kFooter);
  sub->add_option("SCENARIO", options->files, "Scenario files (JSON)")->required();
  sub->callback(
      [options, &exit_code]() { exit_code = guarded([&] { return run_validate(*options); }); });
}

}  // namespace hic::cli
