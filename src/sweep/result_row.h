#pragma once
// One variant's row: typed cells in the order of the sweep's columns, rendered as a CSV line
// (one header, pandas-ready: numbers in the shortest form that reads back exactly, empty for
// "does not apply", strings quoted when they need it) and as a JSON line (the same names; null
// for "does not apply" and for NaN).
#include <cstdint>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

namespace hic::sweep {

using Cell = std::variant<std::monostate, double, std::int64_t, bool, std::string>;

class Columns {
 public:
  void add(const std::string& name);  // once per name; a repeated name is ignored
  const std::vector<std::string>& names() const { return names_; }
  // Position of `name`, or -1.
  long find(const std::string& name) const;
  std::size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, std::size_t> where_;
};

struct Row {
  std::int64_t index = 0;
  std::string status;  // Outcome status word, or "invalid" / "error"
  std::vector<Cell> cells;
};

class RowBuilder {
 public:
  RowBuilder(const Columns& columns, std::int64_t index);
  void set(const std::string& name, Cell value);  // a name not among the columns is dropped
  Row take(std::string status);

 private:
  const Columns* columns_;
  Row row_;
};

std::string csv_header(const Columns& columns);
std::string csv_line(const Row& row);    // ends in '\n'
std::string json_line(const Columns& columns, const Row& row);  // ends in '\n'
std::string format_cell(const Cell& cell);  // as in the CSV, unquoted

// The first `count` fields of a CSV line written by csv_line (index and parameters: never
// quoted), or fewer when the line is shorter.
std::vector<std::string> leading_fields(const std::string& line, std::size_t count);

}  // namespace hic::sweep
