#include <signal.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <string_view>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/exit_codes.h"
#include "common/interrupt.h"

namespace {

// Subcommands whose loops poll hic::interrupt_requested() (the sample loop, the sweep): for
// them the first SIGINT/SIGTERM asks for a stop at the next safe point, with the trace kept as
// FILE.incomplete (docs/reliability.md, "Signals"). The others keep the default action, so
// Ctrl-C stops them at once.
constexpr std::string_view kStoppable[] = {"run", "sweep"};

extern "C" void on_stop_signal(int signal_number) { hic::request_interrupt(signal_number); }

void stop_at_next_sample_on_signals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: a second Ctrl-C kills at once; SA_RESTART: I/O is not broken by the first.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  for (const int signal_number : {SIGINT, SIGTERM}) {
    struct sigaction previous {};
    ::sigaction(signal_number, nullptr, &previous);
    // A signal ignored by whoever started us (nohup, a background job) stays ignored.
    if (previous.sa_handler != SIG_IGN) ::sigaction(signal_number, &action, nullptr);
  }
}

// Under a file-size limit (ulimit -f, a batch system's RLIMIT_FSIZE) write(2) then fails with
// EFBIG, an I/O error with a message and FILE.incomplete, instead of SIGXFSZ killing us.
void ignore_file_size_signal() { ::signal(SIGXFSZ, SIG_IGN); }

void prepare_subcommands(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    sub->footer(sub->get_footer() + "\n" + hic::cli::kExitCodesFooter);
    for (const std::string_view name : kStoppable) {
      if (sub->get_name() == name) {
        sub->preparse_callback([](std::size_t) { stop_at_next_sample_on_signals(); });
      }
    }
  }
  app.footer(
      "Run `hic-sim SUBCOMMAND --help` for its options and examples; `hic-sim run` with no\n"
      "file runs the built-in peg-in-the-hole task.\n" +
      std::string(hic::cli::kExitCodesFooter));
}

}  // namespace

int main(int argc, char** argv) {
  ignore_file_size_signal();
  CLI::App app{"hic-sim: scenario simulator for hybrid impedance control of robot manipulators"};
  app.set_version_flag("--version", hic::cli::version_line());
  app.require_subcommand(0, 1);

  int exit_code = hic::cli::kExitOk;
  hic::cli::setup_validate(app, exit_code);
  hic::cli::setup_check_duality(app, exit_code);
  hic::cli::setup_run(app, exit_code);
  hic::cli::setup_diff(app, exit_code);
  hic::cli::setup_analyze(app, exit_code);
  hic::cli::setup_plot(app, exit_code);
  hic::cli::setup_sweep(app, exit_code);
  hic::cli::setup_design(app, exit_code);
  prepare_subcommands(app);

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
