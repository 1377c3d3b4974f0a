#include "py_analysis.h"

#include <cmath>
#include <complex>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "algebra/impedance_parser.h"
#include "analysis/analysis_report.h"
#include "analysis/diff_report_format.h"
#include "analysis/duality_report.h"
#include "analysis/frequency_response.h"
#include "analysis/trace_diff.h"
#include "common/error.h"
#include "io/trace_reader.h"
#include "json_to_python.h"
#include "py_scenario.h"

namespace py = pybind11;
using hic::scenario::ParameterMap;

namespace hicsim {
namespace {

py::object duality_of_scenario(const PyScenario& s) {
  const auto checks = hic::analysis::duality_checks(*s.model);
  return to_python(hic::analysis::duality_report_json(checks, hic::analysis::all_ok(checks)));
}

// The keyword arguments name the place, as the CLI's options do ("--env: column 4: ...").
hic::Rational impedance_argument(const std::string& argument, const std::string& text,
                                 const ParameterMap& params) {
  try {
    return hic::parse_impedance(text, params);
  } catch (const hic::InputError& e) {
    throw e.within(argument, "");
  }
}

py::object duality_of_pair(const std::string& environment, const std::string& manipulator,
                           const std::string& mode, const ParameterMap& params) {
  hic::Rational Ze = impedance_argument("env", environment, params);
  hic::Rational Zm = impedance_argument("manipulator", manipulator, params);
  const hic::ControlMode control_mode = hic::parse_control_mode(mode);
  const std::vector<hic::analysis::DualityCheck> checks{hic::analysis::make_duality_check(
      std::nullopt, 1, environment, std::move(Ze), manipulator, std::move(Zm), control_mode)};
  return to_python(hic::analysis::duality_report_json(checks, hic::analysis::all_ok(checks)));
}

py::array_t<std::complex<double>> complex_array(const std::vector<std::complex<double>>& v) {
  py::array_t<std::complex<double>> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

// The report of `hic-sim analyze --json` and, on `omega`, every frequency response
// (the curves of `analyze --csv`) as complex arrays.
py::object analyze(const PyScenario& s, const std::vector<double>& omega, bool edges,
                   bool sampled) {
  hic::analysis::AnalyzeOptions options;
  options.edges = edges;
  hic::analysis::AnalysisReport report;
  hic::analysis::BodeTable table;
  {
    py::gil_scoped_release release;
    report = hic::analysis::analyze_scenario(*s.compiled, options);
    table = hic::analysis::bode_table(report, omega, sampled);
  }
  py::dict responses;
  for (const auto& curve : table.curves) responses[py::str(curve.name)] = complex_array(curve.values);
  py::dict out;
  out["report"] = to_python(hic::analysis::report_to_json(report));
  out["omega"] = py::array_t<double>(static_cast<py::ssize_t>(table.omega.size()),
                                     table.omega.data());
  out["responses"] = responses;
  return out;
}

// A trace from columns: (name, float64 array) for numeric columns, (name, list of str) for
// text columns, all of one length.
hic::Trace make_trace(const std::string& source, const std::vector<py::tuple>& columns) {
  hic::Trace trace;
  trace.source = source;
  std::size_t rows = 0;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const auto name = columns[k][0].cast<std::string>();
    const py::object data = columns[k][1];
    const bool is_text = py::isinstance<py::list>(data);
    trace.names.push_back(name);
    trace.is_text.push_back(is_text);
    if (is_text) {
      trace.text.push_back(data.cast<std::vector<std::string>>());
      trace.numeric.emplace_back(trace.text.back().size(), std::nan(""));
    } else {
      const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(data);
      if (!array || array.ndim() != 1) {
        throw hic::InputError("column '" + name + "' is not a one-dimensional array",
                              {source, "", std::nullopt});
      }
      trace.numeric.emplace_back(array.data(), array.data() + array.size());
      trace.text.emplace_back();
    }
    const std::size_t n = trace.numeric.back().size();
    if (k == 0) rows = n;
    if (n != rows) {
      throw hic::InputError("column '" + name + "' has " + std::to_string(n) + " rows, column '" +
                                trace.names.front() + "' has " + std::to_string(rows),
                            {source, "", std::nullopt});
    }
  }
  return trace;
}

hic::Tolerance tolerance_of(const py::handle& value) {
  hic::Tolerance t;
  const auto d = value.cast<std::map<std::string, double>>();
  for (const auto& [key, number] : d) {
    if (key == "atol") {
      t.atol = number;
    } else if (key == "rtol") {
      t.rtol = number;
    } else {
      throw hic::InputError("a tolerance has 'atol' and 'rtol', not '" + key + "'");
    }
  }
  return t;
}

py::object diff(const hic::Trace& expected, const hic::Trace& actual, double atol, double rtol,
                const py::dict& per_column, bool interpolate,
                const std::vector<std::string>& ignore) {
  hic::DiffOptions options;
  options.defaults = {atol, rtol};
  for (const auto& [name, tolerance] : per_column) {
    options.per_column[name.cast<std::string>()] = tolerance_of(tolerance);
  }
  options.interpolate = interpolate;
  options.ignore_columns = ignore;
  hic::DiffReport report;
  {
    py::gil_scoped_release release;
    report = hic::diff_traces(expected, actual, options);
  }
  return to_python(hic::diff_report_json(report));
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def("check_duality_scenario", &duality_of_scenario, py::arg("scenario"));
  m.def("check_duality_pair", &duality_of_pair, py::arg("env"), py::arg("manipulator"),
        py::arg("mode"), py::arg("params") = ParameterMap{});
  m.def("analyze", &analyze, py::arg("scenario"), py::arg("omega"), py::arg("edges") = true,
        py::arg("sampled") = true);
  m.def("log_grid", &hic::analysis::log_grid, py::arg("start"), py::arg("stop"),
        py::arg("points"), "Log-spaced frequencies from `start` to `stop` rad/s.");

  py::class_<hic::Trace>(m, "Trace", "A trace as hic-sim diff reads it: named columns.")
      .def_property_readonly("source", [](const hic::Trace& t) { return t.source; })
      .def_property_readonly("names", [](const hic::Trace& t) { return t.names; })
      .def_property_readonly("rows", &hic::Trace::rows)
      .def(
          "column",
          [](const hic::Trace& t, const std::string& name) -> py::object {
            const auto k = t.index_of(name);
            if (!k) throw py::key_error(name);
            if (t.is_text[*k]) return py::cast(t.text[*k]);
            return py::array_t<double>(static_cast<py::ssize_t>(t.numeric[*k].size()),
                                       t.numeric[*k].data());
          },
          py::arg("name"), "A numeric column as a float64 array, a text column as a list.");
  m.attr("DEFAULT_ATOL") = hic::kDefaultAtol;
  m.attr("DEFAULT_RTOL") = hic::kDefaultRtol;
  m.def("read_trace", &hic::read_trace, py::arg("path"), "Reads a trace CSV file.");
  m.def("make_trace", &make_trace, py::arg("source"), py::arg("columns"));
  m.def("diff", &diff, py::arg("expected"), py::arg("actual"), py::arg("atol"), py::arg("rtol"),
        py::arg("per_column"), py::arg("interpolate"), py::arg("ignore"));
}

}  // namespace hicsim
