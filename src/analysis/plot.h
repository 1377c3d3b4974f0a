#pragma once
// Figures rendered by gnuplot (Debian's gnuplot-nox): a figure is one or more panels stacked
// vertically, each with its series, axis labels and optional vertical markers (stage
// boundaries). The script is generated text; the data travel inside it as datablocks, and
// gnuplot reads it on stdin. The terminal follows the output's extension: .svg -> svg,
// .png -> pngcairo. docs/plots.md.
#include <string>
#include <vector>

namespace hic::analysis {

struct PlotSeries {
  std::vector<double> x, y;  // same length; NaN breaks the line
  std::string label;         // legend entry
  std::string style;         // gnuplot "with" clause; "" = "lines lw 1.5"
  std::vector<double> z;     // a 3-D panel's third coordinate (same length); empty in 2-D
};

struct VerticalMarker {
  double x = 0.0;
  std::string label;  // printed at the top of the panel
};

struct PlotPanel {
  std::vector<PlotSeries> series;
  std::string xlabel, ylabel;  // with units: "time t (s)"
  bool log_x = false;
  bool equal_aspect = false;            // same scale on both axes (a path in the plane)
  bool three_d = false;                 // gnuplot splot of (x, y, z), e.g. a tool path in 3-D
  std::string zlabel;
  std::vector<VerticalMarker> markers;  // stage boundaries
};

struct Figure {
  std::string title;
  std::vector<PlotPanel> panels;
  int width = 900, height = 600;  // pixels (svg: user units)
};

// The gnuplot script that draws `figure` into `output` (.svg or .png). Throws InputError for
// another extension, an empty figure or a series whose x and y differ in length.
std::string gnuplot_script(const Figure& figure, const std::string& output);

// Runs gnuplot on the script (on stdin). The executable is $HIC_GNUPLOT if set, else
// `gnuplot` on PATH. Throws IoError when gnuplot is missing ("install gnuplot-nox"), fails
// (with its messages), or leaves no non-empty output file. `script_copy`, when not empty,
// receives the script too.
void render_figure(const Figure& figure, const std::string& output,
                   const std::string& script_copy = "");

}  // namespace hic::analysis
