#pragma once
// The end-of-run summary of `hic-sim run`, for people (text) and machines (JSON).
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/run_summary.h"

namespace hic::io {

struct RunContext {
  std::string scenario_name;
  std::string scenario_file;  // "" for the built-in default
  std::string trace_path;     // final path of the trace, "" when none was written
  bool trace_complete = true;
};

nlohmann::json run_report_json(const sim::RunSummary& summary, const RunContext& context);
void print_run_report(std::ostream& out, const sim::RunSummary& summary, const RunContext& context);

}  // namespace hic::io
