#pragma once
// Each subcommand lives in its own file cmd_<name>.cpp, with an options struct,
// setup_<name>(app, exit_code) that registers it and run_<name>(options) that does the work.
// main.cpp only assembles them (CLI11's examples/subcom_in_files).
#include <CLI/CLI.hpp>

namespace hic::cli {
void setup_validate(CLI::App& app, int& exit_code);
void setup_check_duality(CLI::App& app, int& exit_code);
void setup_run(CLI::App& app, int& exit_code);
void setup_diff(CLI::App& app, int& exit_code);
void setup_analyze(CLI::App& app, int& exit_code);
void setup_plot(CLI::App& app, int& exit_code);
void setup_sweep(CLI::App& app, int& exit_code);
void setup_design(CLI::App& app, int& exit_code);
}  // namespace hic::cli
