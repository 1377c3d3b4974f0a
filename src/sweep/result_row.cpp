#include "sweep/result_row.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "analysis/format_shortest.h"

namespace hic::sweep {

void Columns::add(const std::string& name) {
  if (where_.emplace(name, names_.size()).second) names_.push_back(name);
}

long Columns::find(const std::string& name) const {
  const auto it = where_.find(name);
  return it == where_.end() ? -1 : static_cast<long>(it->second);
}

RowBuilder::RowBuilder(const Columns& columns, std::int64_t index) : columns_(&columns) {
  row_.index = index;
  row_.cells.resize(columns.size());
  set("index", index);
}

void RowBuilder::set(const std::string& name, Cell value) {
  const long at = columns_->find(name);
  if (at >= 0) row_.cells[static_cast<std::size_t>(at)] = std::move(value);
}

Row RowBuilder::take(std::string status) {
  row_.status = std::move(status);
  set("status", row_.status);
  return std::move(row_);
}

std::string format_cell(const Cell& cell) {
  struct Visitor {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(double v) const { return std::isnan(v) ? "nan" : format_shortest(v); }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return v; }
  };
  return std::visit(Visitor{}, cell);
}

namespace {

// RFC 4180: quoted when it holds a separator, a quote or a line break; quotes doubled.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

}  // namespace

std::string csv_header(const Columns& columns) {
  std::string out;
  for (std::size_t k = 0; k < columns.size(); ++k) out += (k ? "," : "") + columns.names()[k];
  return out + '\n';
}

std::string csv_line(const Row& row) {
  std::string out;
  for (std::size_t k = 0; k < row.cells.size(); ++k) {
    if (k) out += ',';
    out += csv_field(format_cell(row.cells[k]));
  }
  return out + '\n';
}

std::string json_line(const Columns& columns, const Row& row) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < row.cells.size(); ++k) {
    const Cell& cell = row.cells[k];
    nlohmann::ordered_json& slot = j[columns.names()[k]];
    if (const auto* d = std::get_if<double>(&cell)) {
      if (std::isfinite(*d)) slot = *d;
    } else if (const auto* i = std::get_if<std::int64_t>(&cell)) {
      slot = *i;
    } else if (const auto* b = std::get_if<bool>(&cell)) {
      slot = *b;
    } else if (const auto* s = std::get_if<std::string>(&cell)) {
      slot = *s;
    }
  }
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + '\n';
}

std::vector<std::string> leading_fields(const std::string& line, std::size_t count) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (out.size() < count && start <= line.size()) {
    std::size_t end = line.find_first_of(",\n", start);
    if (end == std::string::npos) end = line.size();
    out.push_back(line.substr(start, end - start));
    if (end >= line.size() || line[end] == '\n') break;
    start = end + 1;
  }
  return out;
}

}  // namespace hic::sweep
