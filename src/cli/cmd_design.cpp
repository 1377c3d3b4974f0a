// hic-sim design: impedance parameters that stay dual, stable (and passive) for every
// environment of a range (docs/design.md). The library (impedance_design/) decides; this file
// reads the options, writes the outputs and prints.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "analysis/plot.h"
#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/exit_codes.h"
#include "cli/guarded.h"
#include "cli/inputs.h"
#include "common/error.h"
#include "impedance_design/design_chart.h"
#include "impedance_design/design_loader.h"
#include "impedance_design/design_scenario.h"
#include "impedance_design/design_study.h"
#include "json/json_document.h"
#include "sweep/result_files.h"

namespace hic::cli {

namespace {

struct DesignOptions {
  std::string file;
  std::string out_dir;
  std::vector<std::string> formats = {"svg", "png", "pdf"};
  int jobs = 0;
  bool json = false;
  bool no_verify = false;
  bool no_chart = false;
  CommonOptions common;
};

int run_design(const DesignOptions& o) {
  if (o.file.empty()) throw InputError("give a DESIGN file (see --help)");
  // '-' is standard input; its scenario path is then relative to the working directory.
  const impedance_design::DesignSpec spec =
      o.file == "-" ? impedance_design::parse_design(json::parse_json_text(read_stdin_once(), kStdinLabel),
                                                     kStdinLabel, ".")
                    : impedance_design::load_design(o.file);
  verbose_note(o.common, std::string(spec.search.method ==
                                             impedance_design::SearchSpec::Method::Optimize
                                         ? "optimising, then evaluating the chart's grid of "
                                         : "evaluating the grid of ") +
                             spec.name);
  const impedance_design::DesignStudy study(spec, {o.jobs, !o.no_verify});
  const std::string dir = o.out_dir.empty() ? spec.name + "-design" : o.out_dir;
  sweep::check_output_directory(dir, "-o");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("cannot create the output directory '" + dir + "': " + ec.message());
  std::vector<std::string> written;
  if (!o.no_chart) {
    const analysis::Figure figure = impedance_design::design_chart(
        spec, study.grid(), study.best() ? &*study.best() : nullptr);
    for (const auto& ext : o.formats) {
      const std::string path = (std::filesystem::path(dir) / (spec.name + "." + ext)).string();
      analysis::render_figure(figure, path);
      written.push_back(path);
    }
  }
  if (const auto doc = study.scenario_document()) {
    const std::string path = (std::filesystem::path(dir) / (spec.name + ".scenario.json")).string();
    impedance_design::write_text_file(path, doc->dump(2) + "\n");
    written.push_back(path);
  }
  nlohmann::json report = study.report_json();
  report["outputs"] = written;
  const std::string report_path = (std::filesystem::path(dir) / (spec.name + ".report.json")).string();
  impedance_design::write_text_file(report_path, report.dump(2) + "\n");
  written.push_back(report_path);
  if (o.json) {
    std::cout << report.dump(2) << '\n';
  } else if (!o.common.quiet) {
    std::cout << study.report_text();
    for (const auto& w : written) std::cout << "wrote " << w << '\n';
  }
  for (const auto& w : study.warnings()) std::cerr << "hic-sim: warning: " << w << '\n';
  return study.feasible() ? kExitOk : kExitFailed;
}

constexpr const char* kFooter =
    R"(Searches the grid of the design file's two free manipulator parameters for the design
that meets every constraint (duality, sampled-data stability with a margin, optional
Colgate-Schenkel passivity, steady-state error, overshoot, settling, peak force) for every
environment of the range, and picks the best by the objective. Writes to DIR the chart
(<name>.svg/.png/.pdf: feasible region for the worst environment, stability edge,
passivity boundary, objective contours, chosen design), the ready-to-run scenario
(<name>.scenario.json) and the report (<name>.report.json, also --json); then simulates
the chosen design against the worst environments and warns where simulation and
prediction disagree. See docs/design.md.

Examples:
  hic-sim design scenarios/designs/force_capacitive_two_decades.json -o out/force
  hic-sim design scenarios/designs/position_resistive_range.json --json -j 2
  hic-sim run out/force/force_capacitive_two_decades.scenario.json

Exit status: 0 a feasible design was found, 1 no candidate is feasible, 2 unreadable or
invalid input, 3 an output could not be written.)";

}  // namespace

void setup_design(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DesignOptions>();
  CLI::App* sub = app.add_subcommand(
      "design", "Find impedance parameters that stay dual, stable and fast over a range of environments");
  sub->footer(kFooter);
  sub->add_option("DESIGN", o->file, "Design file (JSON, docs/design.md); - for standard input");
  sub->add_option("-o,--out", o->out_dir, "Output directory (default: <name>-design)")
      ->type_name("DIR");
  sub->add_option("--format", o->formats, "Chart formats (default: svg png pdf)")
      ->check(CLI::IsMember({"svg", "png", "pdf"}))
      ->type_name("svg|png|pdf");
  sub->add_option("-j,--jobs", o->jobs, "Worker threads (default: all cores)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", o->json, "Print the report as JSON");
  sub->add_flag("--no-verify", o->no_verify, "Do not simulate the chosen design");
  sub->add_flag("--no-chart", o->no_chart, "Do not draw the chart");
  add_common_options(sub, o->common);
  sub->callback([o, &exit_code]() { exit_code = guarded([&] { return run_design(*o); }); });
}

}  // namespace hic::cli
