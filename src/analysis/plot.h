#pragma once
// Figures rendered by gnuplot (Debian's gnuplot-nox): a figure is one or more panels stacked
// vertically, each with its series, axis labels and optional vertical markers (stage
// boundaries). The script is generated text; the data travel inside it as datablocks, and
// gnuplot reads it on stdin. The terminal follows the output's extension: .svg -> svg,
// .png -> pngcairo, .pdf -> pdfcairo. docs/plots.md.
#include <cstddef>
#include <optional>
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

// An axis range; an absent end is autoscaled ("LO:HI", ":HI", "LO:" on the command line).
struct AxisRange {
  std::optional<double> low, high;
};

// Parses "LO:HI" with either end optional; throws InputError naming `option` otherwise
// (not two numbers, or LO >= HI).
AxisRange parse_axis_range(const std::string& option, const std::string& text);

// The gnuplot style of a panel's series number `index` whose own style is "": a colour of
// the palette, dashed once the palette is used up.
std::string default_series_style(std::size_t index);

enum class KeyPlace {
  OutsideRight,  // beside the panel (time plots: the curves keep the whole width)
  InsideCompact,  // small, boxed, inside the panel's bottom left corner (Bode magnitude)
  None            // no legend (a panel that repeats the one above: Bode phase)
};

struct PlotPanel {
  std::vector<PlotSeries> series;
  std::string xlabel, ylabel;  // with units: "time t (s)"
  bool log_x = false, log_y = false;
  AxisRange xrange, yrange;
  bool equal_aspect = false;            // same scale on both axes (a path in the plane)
  bool three_d = false;                 // gnuplot splot of (x, y, z), e.g. a tool path in 3-D
  std::string zlabel;
  std::vector<VerticalMarker> markers;  // stage boundaries
  KeyPlace key = KeyPlace::OutsideRight;
};

struct Figure {
  std::string title;
  std::vector<PlotPanel> panels;
  int width = 900, height = 600;  // pixels (svg: user units; pdf: 100 px per inch)
};

// The gnuplot script that draws `figure` into `output` (.svg, .png or .pdf). Panels of a
// multi-panel figure share the left and right margins, so their horizontal axes line up;
// autoscaled y ranges get a 5 % margin above and below, so that a constant command is not
// hidden under the border. Throws InputError for another extension, an empty figure or a
// series whose x and y differ in length.
std::string gnuplot_script(const Figure& figure, const std::string& output);

// Runs gnuplot on the script (on stdin). The executable is $HIC_GNUPLOT if set, else
// `gnuplot` on PATH. Throws IoError when gnuplot is missing ("install gnuplot-nox"), fails
// (with its messages), or leaves no non-empty output file. `script_copy`, when not empty,
// receives the script too.
void render_figure(const Figure& figure, const std::string& output,
                   const std::string& script_copy = "");

}  // namespace hic::analysis
