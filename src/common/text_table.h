#pragma once
// Rows of cells printed as columns padded to their widest cell, two spaces apart (the text
// reports of check-duality and design).
#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

namespace hic {

inline void print_table(const std::vector<std::vector<std::string>>& rows, std::ostream& out) {
  if (rows.empty()) return;
  std::vector<std::size_t> width(rows.front().size(), 0);
  for (const auto& row : rows) {
    for (std::size_t k = 0; k < row.size() && k < width.size(); ++k) {
      width[k] = std::max(width[k], row[k].size());
    }
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t k = 0; k < row.size(); ++k) {
      line += row[k];
      if (k + 1 < row.size() && k < width.size()) line += std::string(width[k] - row[k].size() + 2, ' ');
    }
    out << line << '\n';
  }
}

}  // namespace hic
