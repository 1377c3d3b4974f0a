#pragma once
// Options every subcommand takes (docs/scenario-format.md, "Command line"): --version,
// -q/--quiet (results only: no report for people, no "ok"/"wrote" lines; errors and failed
// checks still on stderr) and -v/--verbose (what is being done, on stderr). Results go to
// standard output, diagnostics to standard error, in every mode.
#include <string>

#include <CLI/CLI.hpp>

namespace hic::cli {

struct CommonOptions {
  bool quiet = false;
  bool verbose = false;
};

void add_common_options(CLI::App* sub, CommonOptions& options);

// "hic-sim: <message>" on stderr when --verbose.
void verbose_note(const CommonOptions& options, const std::string& message);

// The one version line of `hic-sim --version` and of every `hic-sim SUB --version`.
std::string version_line();

}  // namespace hic::cli
