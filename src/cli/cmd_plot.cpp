// hic-sim plot: figures from a trace or an analysis CSV through gnuplot
// (analysis/plot_figures.h, analysis/plot.h, docs/plots.md).
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/plot.h"
#include "analysis/plot_figures.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/guarded.h"
#include "common/error.h"
#include "io/builtin_scenarios.h"
#include "io/scenario_loader.h"
#include "io/trace_reader.h"

namespace hic::cli {
namespace {

struct PlotCliOptions {
  std::string trace;
  std::vector<std::string> columns;
  std::string x = "t";
  std::string output;
  std::string title;
  int figure = 0;        // 11, 12, 13: the peg-in-the-hole figures
  bool path3d = false;   // the tool path in 3-D (splot)
  std::string scenario;  // for the surface of Fig. 11
  std::string bode;      // analysis CSV
  std::string script;    // also write the gnuplot script here
  int width = 0, height = 0;
};

// The surface of Fig. 11: from --scenario, else the built-in peg-in-the-hole scenario.
std::optional<scenario::SurfaceSpec> surface_of(const PlotCliOptions& cli) {
  const scenario::Scenario s =
      cli.scenario.empty() ? io::load_default_scenario() : io::load_scenario(cli.scenario);
  if (const auto* arm = std::get_if<scenario::ArmPlant>(&s.plant)) return arm->surface;
  if (const auto* chain = std::get_if<scenario::SerialChainPlant>(&s.plant)) return chain->surface;
  return std::nullopt;
}

analysis::Figure make_figure(const PlotCliOptions& cli) {
  if (!cli.bode.empty()) {
    if (!cli.trace.empty()) throw InputError("give either TRACE or --bode ANALYSIS.csv, not both");
    return analysis::bode_figure(read_trace(cli.bode), cli.columns, cli.title);
  }
  if (cli.trace.empty()) throw InputError("nothing to plot: give TRACE.csv or --bode ANALYSIS.csv");
  const Trace trace = read_trace(cli.trace);
  if (cli.path3d) {
    if (!cli.columns.empty() || cli.figure != 0) {
      throw InputError("--path3d chooses its own columns; drop --columns and --figure");
    }
    return analysis::path3d_figure(trace, cli.title);
  }
  if (cli.figure != 0) {
    if (!cli.columns.empty()) throw InputError("--figure chooses its own columns; drop --columns");
    analysis::Figure f =
        analysis::peg_figure(cli.figure, trace, cli.figure == 11 ? surface_of(cli) : std::nullopt);
    if (!cli.title.empty()) f.title = cli.title;
    return f;
  }
  return analysis::trace_figure(trace, cli.columns, cli.x, cli.title);
}

std::string default_output(const PlotCliOptions& cli) {
  const std::string source = cli.bode.empty() ? cli.trace : cli.bode;
  return std::filesystem::path(source).replace_extension(".svg").string();
}

int run_plot(const PlotCliOptions& cli) {
  analysis::Figure figure = make_figure(cli);
  if (cli.width > 0) figure.width = cli.width;
  if (cli.height > 0) figure.height = cli.height;
  const std::string output = cli.output.empty() ? default_output(cli) : cli.output;
  analysis::render_figure(figure, output, cli.script);
  std::cout << "wrote " << output << '\n';
  return kExitOk;
}

constexpr const char* kFooter =
    R"(Units come from the column names (docs/trace-format.md); stage boundaries are dashed
vertical lines. The output's extension picks the format: .svg or .png. Needs gnuplot
(Debian: gnuplot-nox); $HIC_GNUPLOT names another executable. See docs/plots.md.
Examples:
  hic-sim plot peg.csv --columns x1,xm1 -o x1.svg
  hic-sim plot peg.csv --figure 11 --scenario scenarios/peg_in_hole.json -o fig11.png
  hic-sim plot --bode fig6.csv --columns grind.1.v/v_e -o fig6-bode.svg
Exit status: 0 written, 2 bad input or option, 3 gnuplot missing or failed, I/O error.)";

}  // namespace

void setup_plot(CLI::App& app, int& exit_code) {
  auto cli = std::make_shared<PlotCliOptions>();
  CLI::App* sub = app.add_subcommand("plot", "Figures (SVG, PNG) from a trace or an analysis CSV");
  sub->footer(kFooter);
  sub->add_option("TRACE", cli->trace, "Trace CSV written by hic-sim run");
  sub->add_option("--columns", cli->columns,
                  "Columns to plot, comma-separated (with --bode: curve names; default all)")
      ->delimiter(',')
      ->type_name("COL,...");
  sub->add_option("--x", cli->x, "Column on the horizontal axis")->capture_default_str();
  sub->add_option("-o,--output", cli->output, "Output file, .svg or .png (default TRACE.svg)");
  sub->add_option("--title", cli->title, "Figure title");
  sub->add_option("--figure", cli->figure, "A peg-in-the-hole figure of the paper: 11, 12 or 13");
  sub->add_flag("--path3d", cli->path3d,
                "The tool path of a three-axis trace in 3-D (x1, x2, x3 and p1, p2, p3; splot)");
  sub->add_option("--scenario", cli->scenario,
                  "Scenario with the surface for --figure 11 (default: built-in peg_in_hole)");
  sub->add_option("--bode", cli->bode, "Bode plot of an analysis CSV (hic-sim analyze --csv)")
      ->type_name("ANALYSIS.csv");
  sub->add_option("--script", cli->script, "Also write the gnuplot script to FILE")
      ->type_name("FILE");
  sub->add_option("--width", cli->width, "Width in pixels");
  sub->add_option("--height", cli->height, "Height in pixels");
  sub->callback([cli, &exit_code]() { exit_code = guarded([&] { return run_plot(*cli); }); });
}

}  // namespace hic::cli
