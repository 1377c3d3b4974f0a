// hic-sim run [SCENARIO.json] [-o FILE] [--every N] [--param NAME=VALUE]... [--json]
//             [--allow-long]
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/guarded.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "io/builtin_scenarios.h"
#include "io/run_report.h"
#include "io/run_size.h"
#include "io/scenario_loader.h"
#include "io/trace_writer.h"
#include "engine/simulation.h"

namespace hic::cli {
namespace {

struct RunOptions {
  std::string scenario;  // empty: the built-in default (peg-in-the-hole)
  std::string output;    // empty: <scenario name>.csv; "-": stdout
  bool no_trace = false;
  int every = 0;  // 0: the scenario's output.every
  std::vector<std::string> params;
  bool json = false;
  bool allow_long = false;  // lifts io/run_size.h's limits
};

class WriterSink final : public sim::TraceSink {
 public:
  explicit WriterSink(io::TraceWriter& writer) : writer_(writer) {}
  void row(double t, std::string_view stage, const double* values) override {
    writer_.row(t, stage, values);
  }

 private:
  io::TraceWriter& writer_;
};

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// A run far larger than any figure of the paper is most likely a typo (1e9 s for 1e0 s):
// refused before it starts, exit 2, unless --allow-long.
void check_run_size(const scenario::Scenario& s, std::size_t columns, int every, bool trace) {
  const io::RunSize size = io::estimate_run_size(s, columns, every, trace);
  if (size.within_limits()) return;
  std::string message = "a run of " + number(s.duration) + " s at " +
                        number(s.controller.sample_rate) + " Hz is " + number(size.samples) +
                        " controller samples";
  if (trace) message += " and would write up to " + number(size.trace_bytes / 1e9) + " GB of trace";
  message += " (limits: " + number(io::kMaxRunSamples) + " samples, " +
             number(io::kMaxTraceBytes / 1e9) + " GB)";
  const std::int64_t every_needed = io::every_within_limits(s, columns);
  if (trace && size.samples <= io::kMaxRunSamples && every_needed > 0) {
    message += "; write fewer rows with --every " + std::to_string(every_needed) +
               " (or more), or --no-trace";
  }
  message += "; --allow-long runs it anyway";
  throw InputError(message, Location{s.file, "/duration", std::nullopt});
}

// A write error (disk full, EFBIG under ulimit -f) in the middle of the run: keep the rows
// written so far as FILE.incomplete and say so in the message (exit 3).
[[noreturn]] void fail_writing(io::TraceWriter& writer, const IoError& error) {
  std::string message = error.what();
  try {
    if (!writer.finished()) writer.finish_incomplete();
  } catch (const IoError&) {
    // The first error is the one to report; the data stays where final_path() says.
  }
  if (!writer.writes_through()) message += "; the rows written so far are in '" +
                                           writer.final_path() + "'";
  throw IoError(message);
}

int run_scenario(const RunOptions& o) {
  const scenario::ParameterMap overrides = io::parse_parameter_assignments(o.params);
  const scenario::Scenario s = o.scenario.empty() ? io::load_default_scenario(overrides)
                                                  : io::load_scenario(o.scenario, overrides);
  sim::Simulation simulation(s);
  const int every = o.every > 0 ? o.every : s.output.every;
  if (!o.allow_long) check_run_size(s, simulation.trace_columns().size(), every, !o.no_trace);

  io::RunContext context{s.name, s.file, "", true};
  std::optional<io::TraceWriter> writer;
  std::optional<WriterSink> sink;
  if (!o.no_trace) {
    std::vector<std::string> inputs;
    if (!s.file.empty()) inputs.push_back(s.file);
    writer.emplace(o.output.empty() ? s.name + ".csv" : o.output, simulation.trace_columns(),
                   inputs);
    for (const auto& stale : writer->removed_stale()) {
      std::cerr << "hic-sim: removed '" << stale << "', left by a run that was killed\n";
    }
    sink.emplace(*writer);
  }
  std::optional<sim::RunSummary> result;
  try {
    result = simulation.run(sink ? &*sink : nullptr, every);
    if (writer && result->outcome.ok()) writer->finish();
    if (writer && !result->outcome.ok()) writer->finish_incomplete();
  } catch (const IoError& e) {
    if (!writer) throw;
    fail_writing(*writer, e);
  }
  const sim::RunSummary& summary = *result;
  if (writer) {
    context.trace_path = writer->final_path();
    context.trace_complete = summary.outcome.ok();
  }
  // With the trace on stdout the report goes to stderr, so the two never mix.
  std::ostream& out = o.output == "-" ? std::cerr : std::cout;
  if (o.json) {
    out << io::run_report_json(summary, context).dump(2) << '\n';
  } else {
    io::print_run_report(out, summary, context);
  }
  if (summary.outcome.status == sim::Outcome::Status::Interrupted) {
    const int signal_number = interrupt_signal().load();
    std::cerr << "hic-sim: interrupted (signal " << signal_number << ") at t = "
              << summary.outcome.time << " s in stage '" << summary.outcome.stage << "'";
    if (writer && !writer->writes_through()) {
      std::cerr << "; the trace so far is in '" << writer->final_path() << "'";
    }
    std::cerr << '\n';
    return exit_for_signal(signal_number);
  }
  if (!summary.outcome.ok()) {
    std::cerr << "hic-sim: run failed: " << sim::to_string(summary.outcome.status)
              << " at t = " << summary.outcome.time << " s in stage '" << summary.outcome.stage
              << "': " << summary.outcome.message << '\n';
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace

void setup_run(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "Simulate a scenario (the built-in peg-in-the-hole task when none is given)");
  sub->add_option("scenario", options->scenario, "Scenario file (JSON)");
  sub->add_option("-o,--output", options->output,
                  "Trace file (CSV; default <scenario name>.csv; '-' for stdout)");
  sub->add_flag("--no-trace", options->no_trace, "Write no trace (summary only)");
  sub->add_option("--every", options->every, "Write one trace row every N controller samples")
      ->check(CLI::PositiveNumber);
  sub->add_option("--param", options->params, "Override a scenario parameter: NAME=VALUE");
  sub->add_flag("--json", options->json, "Print the summary as JSON");
  sub->add_flag("--allow-long", options->allow_long,
                "Run even above the size limits (docs/reliability.md, 'Run size limits')");
  sub->footer(
      "Examples:\n"
      "  hic-sim run scenarios/fig5_resistive_position.json -o fig5.csv\n"
      "  hic-sim run scenarios/fig6_capacitive_notch.json --param w=40 --json -o -\n"
      "  hic-sim run            # the built-in peg-in-the-hole task\n"
      "Exit status: 0 completed, 1 the run failed (timeout, divergence, solver),\n"
      "2 invalid scenario or option, or a run above the size limits (see --allow-long),\n"
      "3 the trace could not be written, 130/143 stopped by SIGINT/SIGTERM.\n"
      "A failed or interrupted run keeps its trace as FILE.incomplete.");
  sub->callback(
      [options, &exit_code]() { exit_code = guarded([&] { return run_scenario(*options); }); });
}

}  // namespace hic::cli
