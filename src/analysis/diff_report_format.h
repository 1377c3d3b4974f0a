#pragma once
// The two renderings of a DiffReport: a table for people and JSON for programs.
// Both are specified in docs/diff.md.
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/trace_diff.h"

namespace hic {

// One line per compared column, failing columns first, then missing/extra columns, the time
// grid's problem if any, and a final verdict line starting with "SAME" or "DIFFERENT".
std::string format_diff_table(const DiffReport& report);

// Non-finite numbers appear as the strings "nan", "inf", "-inf" (JSON has no such numbers);
// bytes that are not UTF-8 (a trace is any bytes) become U+FFFD, so dump() cannot throw.
nlohmann::ordered_json diff_report_json(const DiffReport& report);

}  // namespace hic
