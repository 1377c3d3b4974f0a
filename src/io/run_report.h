#pragma once
// The end-of-run summary of `hic-sim run`, for people (text) and machines (JSON).
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/run_summary.h"

namespace hic::io {

// The design checks `run` performed before integrating (analysis/design_checks.h): the names
// of the checks every axis passed or some axis failed, and one warning per failed axis.
struct DesignChecks {
  bool performed = false;
  std::vector<std::string> passed, failed;
  std::vector<std::string> warnings;
  std::string note;  // why nothing was checked, if so
};

struct RunContext {
  std::string scenario_name;
  std::string scenario_file;  // "" for the built-in default
  std::string trace_path;     // final path of the trace, "" when none was written
  bool trace_complete = true;
  DesignChecks checks;
};

nlohmann::json run_report_json(const sim::RunSummary& summary, const RunContext& context);
void print_run_report(std::ostream& out, const sim::RunSummary& summary, const RunContext& context);

}  // namespace hic::io
