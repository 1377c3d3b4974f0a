#include "analysis/plot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/format_shortest.h"
#include "common/error.h"

namespace hic::analysis {
namespace {

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// A gnuplot double-quoted string.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A gnuplot single-quoted string (file names: no escapes but '').
std::string single_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string terminal(const std::string& output, int width, int height) {
  const std::string ext = extension_of(output);
  const std::string size = " size " + std::to_string(width) + "," + std::to_string(height);
  if (ext == ".pdf") {
    return "set terminal pdfcairo size " + format_shortest(width / 100.0) + "in," +
           format_shortest(height / 100.0) + "in noenhanced font \"sans,9\"";
  }
  if (ext == ".svg") {
    return "set terminal svg" + size +
           " dynamic noenhanced font \"sans,11\" background rgb \"white\"";
  }
  if (ext == ".png") {
    return "set terminal pngcairo" + size + " noenhanced font \"sans,10\" background rgb \"white\"";
  }
  throw InputError("plot output '" + output + "' must end in .svg, .png or .pdf");
}

// A datablock: "x y" rows; a NaN ends the current line segment (a blank line).
void datablock(std::ostream& out, const std::string& name, const PlotSeries& s) {
  if (s.x.size() != s.y.size()) {
    throw InputError("series '" + s.label + "' has " + std::to_string(s.x.size()) +
                     " x values and " + std::to_string(s.y.size()) + " y values");
  }
  const bool with_z = !s.z.empty();
  if (with_z && s.z.size() != s.x.size()) {
    throw InputError("series '" + s.label + "' has " + std::to_string(s.x.size()) +
                     " x values and " + std::to_string(s.z.size()) + " z values");
  }
  out << '$' << name << " << EOD\n";
  bool gap = false;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (with_z && !std::isfinite(s.z[i]))) {
      if (!gap) out << '\n';
      gap = true;
      continue;
    }
    gap = false;
    out << format_shortest(s.x[i]) << ' ' << format_shortest(s.y[i]);
    if (with_z) out << ' ' << format_shortest(s.z[i]);
    out << '\n';
  }
  out << "EOD\n";
}

// Colours that stay apart on screen and in print (Okabe and Ito's palette, then two more),
// one per series in order; series beyond them repeat the colours dashed.
constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00",
                                    "#56B4E9", "#000000", "#F0E442", "#7F3C8D", "#8C564B"};
constexpr std::size_t kColourCount = sizeof kColours / sizeof kColours[0];

std::string range_text(const AxisRange& r) {
  return "[" + (r.low ? format_shortest(*r.low) : std::string("*")) + ":" +
         (r.high ? format_shortest(*r.high) : std::string("*")) + "]";
}

void panel_commands(std::ostream& out, const PlotPanel& p, std::size_t index, bool single,
                    const std::string& title) {
  out << "unset arrow\nunset label\nunset logscale\nset grid\nset autoscale\n";
  switch (p.key) {
    case KeyPlace::OutsideRight:
      out << "set key outside right top noopaque nobox spacing 1 samplen 4 font \",9\"\n";
      break;
    case KeyPlace::InsideCompact:
      out << "set key inside left bottom opaque box spacing 0.9 samplen 2 font \",8\"\n";
      break;
    case KeyPlace::None:
      out << "unset key\n";
      break;
  }
  out << (single && !title.empty() ? "set title " + quoted(title) : std::string("unset title"))
      << '\n';
  out << "set xlabel " << quoted(p.xlabel) << "\nset ylabel " << quoted(p.ylabel) << '\n';
  out << (p.log_x ? "set logscale x\nset format x \"%g\"\n" : "set format x \"% h\"\n");
  out << (p.log_y ? "set logscale y\nset format y \"%g\"\n" : "set format y \"% h\"\n");
  // x: exactly the data (or the range asked for); y: a margin above and below the data, so
  // that a constant command at the top of the range stays visible (no extension to the tics).
  out << "set autoscale xfix\nset autoscale yfix\n";
  out << (p.equal_aspect && !p.three_d ? "set size ratio -1\nset offsets graph 0.02, graph 0.02, graph 0.02, "
                           "graph 0.02\n"
                         : "set size noratio\nset offsets 0, 0, graph 0.05, graph 0.05\n");
  if (p.xrange.low || p.xrange.high) out << "set xrange " << range_text(p.xrange) << '\n';
  if (p.yrange.low || p.yrange.high) out << "set yrange " << range_text(p.yrange) << '\n';
  for (std::size_t m = 0; m < p.markers.size(); ++m) {
    const auto& mk = p.markers[m];
    out << "set arrow from " << format_shortest(mk.x) << ", graph 0 to " << format_shortest(mk.x)
        << ", graph 1 nohead dt 2 lw 1 lc rgb \"#888888\"\n";
    out << "set label " << quoted(mk.label) << " at " << format_shortest(mk.x)
        << ", graph 0.97 left offset 0.3,0 font \",8\" tc rgb \"#555555\"\n";
  }
  // 3-D: splot, z labelled
  if (p.three_d) out << "set zlabel " << quoted(p.zlabel) << " rotate parallel\n";
  out << (p.three_d ? "splot " : "plot ");
  for (std::size_t s = 0; s < p.series.size(); ++s) {
    const auto& series = p.series[s];
    const std::string style = series.style.empty() ? default_series_style(s) : series.style;
    out << (s ? ", \\\n     " : "") << "$d" << index << '_' << s
        << (p.three_d ? " using 1:2:3 with " : " using 1:2 with ") << style << " title "
        << quoted(series.label);
  }
  out << '\n';
}

}  // namespace

std::string default_series_style(std::size_t index) {
  return std::string("lines lw 1.5 lc rgb \"") + kColours[index % kColourCount] + "\"" +
         (index >= kColourCount ? " dt 2" : "");
}

AxisRange parse_axis_range(const std::string& option, const std::string& text) {
  const std::size_t colon = text.find(':');
  const auto fail = [&](const std::string& why) {
    throw InputError(option + " '" + text + "': " + why + "; expected LO:HI, LO: or :HI, e.g. 0:2.5");
  };
  if (colon == std::string::npos) fail("no ':'");
  const auto end = [&](const std::string& part) -> std::optional<double> {
    if (part.empty()) return std::nullopt;
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != part.size() || !std::isfinite(value)) fail("'" + part + "' is not a finite number");
    return value;
  };
  AxisRange r{end(text.substr(0, colon)), end(text.substr(colon + 1))};
  if (r.low && r.high && !(*r.low < *r.high)) fail("LO must be below HI");
  return r;
}

std::string gnuplot_script(const Figure& f, const std::string& output) {
  if (f.panels.empty()) throw InputError("nothing to plot: the figure has no panels");
  std::ostringstream out;
  out << "# generated by hic-sim plot (docs/plots.md)\n";
  out << terminal(output, f.width, f.height) << '\n';
  out << "set output " << single_quoted(output) << '\n';
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    if (f.panels[p].series.empty()) throw InputError("nothing to plot: a panel has no series");
    for (std::size_t s = 0; s < f.panels[p].series.size(); ++s) {
      datablock(out, "d" + std::to_string(p) + "_" + std::to_string(s), f.panels[p].series[s]);
    }
  }
  const bool single = f.panels.size() == 1;
  if (!single) {
    // Fixed left and right margins: the panels' time axes line up whatever their tic labels
    // and legends.
    out << "set multiplot layout " << f.panels.size() << ",1 title " << quoted(f.title) << '\n';
    bool key_outside = false;
    for (const auto& panel : f.panels) key_outside = key_outside || panel.key == KeyPlace::OutsideRight;
    out << "set lmargin at screen 0.1\nset rmargin at screen " << (key_outside ? "0.78" : "0.96")
        << '\n';
  }
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    panel_commands(out, f.panels[p], p, single, f.title);
  }
  if (!single) out << "unset multiplot\n";
  out << "set output\n";
  return out.str();
}

namespace {

std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  file.close();
  if (!file) throw IoError("cannot write '" + path + "'");
}

}  // namespace

void render_figure(const Figure& figure, const std::string& output,
                   const std::string& script_copy) {
  const std::string tmp_output =
      output + ".tmp." + std::to_string(static_cast<long>(::getpid())) + extension_of(output);
  const std::string script = gnuplot_script(figure, tmp_output);
  if (!script_copy.empty()) write_file(script_copy, gnuplot_script(figure, output));

  char script_path[] = "/tmp/hic-plot-XXXXXX";
  const int fd = ::mkstemp(script_path);
  if (fd < 0) throw IoError("cannot create a temporary file for the gnuplot script");
  ::close(fd);
  write_file(script_path, script);

  const char* exe = std::getenv("HIC_GNUPLOT");
  const std::string gnuplot = exe && *exe ? exe : "gnuplot";
  const std::string command =
      "exec " + shell_quoted(gnuplot) + " < " + shell_quoted(script_path) + " 2>&1";
  std::string messages;
  int status = -1;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe)) messages += buffer;
    status = ::pclose(pipe);
  }
  std::filesystem::remove(script_path);
  std::error_code ec;
  const bool exited = status != -1 && WIFEXITED(status);
  const int code = exited ? WEXITSTATUS(status) : -1;
  if (code == 127 || code == 126) {
    std::filesystem::remove(tmp_output, ec);
    throw IoError("cannot run '" + gnuplot +
                  "': not found or not executable; hic-sim plot "
                  "needs gnuplot (Debian: apt-get install gnuplot-nox)");
  }
  const bool made =
      std::filesystem::exists(tmp_output, ec) && std::filesystem::file_size(tmp_output, ec) > 0;
  // gnuplot names the file it was given: the user's name, not the temporary one.
  for (std::size_t at = 0; (at = messages.find(tmp_output, at)) != std::string::npos;) {
    messages.replace(at, tmp_output.size(), output);
    at += output.size();
  }
  if (code != 0 || !made) {
    std::filesystem::remove(tmp_output, ec);
    throw IoError("gnuplot failed (exit status " + std::to_string(code) + ") drawing '" + output +
                  "'" + (messages.empty() ? std::string() : ": " + messages));
  }
  std::filesystem::rename(tmp_output, output, ec);
  if (ec) {
    std::filesystem::remove(tmp_output, ec);
    throw IoError("cannot write plot '" + output + "': " + ec.message());
  }
}

}  // namespace hic::analysis
