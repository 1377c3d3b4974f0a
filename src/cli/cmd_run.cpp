// hic-sim run [SCENARIO.json] [-o FILE] [--every N] [--param NAME=VALUE]... [--json]
#include <iostream>
#include <memory>
#include <optional>

#include "analysis/design_checks.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/guarded.h"
#include "io/builtin_scenarios.h"
#include "io/run_report.h"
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
  bool strict = false;  // a failed design check refuses the run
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

int run_scenario(const RunOptions& o) {
  const scenario::ParameterMap overrides = io::parse_parameter_assignments(o.params);
  const scenario::Scenario s = o.scenario.empty() ? io::load_default_scenario(overrides)
                                                  : io::load_scenario(o.scenario, overrides);
  // The checks of check-duality first (analysis/design_checks.h): warnings, or a refusal.
  const analysis::DesignCheckReport checks = analysis::check_design(s);
  if (o.strict && !checks.ok()) {
    for (const auto& a : checks.axes) {
      if (!a.ok()) std::cerr << "hic-sim: design check failed: " << a.reason << '\n';
    }
    std::cerr << "hic-sim: --strict: not running (see hic-sim check-duality)\n";
    return kExitFailed;
  }
  sim::Simulation simulation(s);

  io::RunContext context{s.name, s.file, "", true, checks.summary()};
  std::optional<io::TraceWriter> writer;
  std::optional<WriterSink> sink;
  if (!o.no_trace) {
    writer.emplace(o.output.empty() ? s.name + ".csv" : o.output, simulation.trace_columns());
    sink.emplace(*writer);
  }
  const sim::RunSummary summary =
      simulation.run(sink ? &*sink : nullptr, o.every > 0 ? o.every : s.output.every);
  if (writer) {
    if (summary.outcome.ok()) {
      writer->finish();
    } else {
      writer->finish_incomplete();
    }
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
  sub->add_flag("--strict", options->strict,
                "Refuse to run (exit 1) when a design check of check-duality fails");
  sub->footer(
      "Examples:\n"
      "  hic-sim run scenarios/fig5_resistive_position.json -o fig5.csv\n"
      "  hic-sim run scenarios/fig6_capacitive_notch.json --param w=40 --json -o -\n"
      "  hic-sim run            # the built-in peg-in-the-hole task\n"
      "Before integrating, run performs the checks of check-duality (duality,\n"
      "realisability, stability, sampled-data stability) and reports failures as warnings.\n"
      "Exit status: 0 completed, 1 the run failed (timeout, divergence, solver) or, with\n"
      "--strict, a design check failed,\n"
      "2 invalid scenario or option, 3 the trace could not be written.\n"
      "A failed run keeps its trace as FILE.incomplete.");
  sub->callback(
      [options, &exit_code]() { exit_code = guarded([&] { return run_scenario(*options); }); });
}

}  // namespace hic::cli
