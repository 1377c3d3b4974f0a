#pragma once
// The names an impedance or expression text reads: its identifiers ([A-Za-z_][A-Za-z0-9_]*),
// skipping numbers with their exponents ("1e-3" reads no `e`). Used to check that every
// parameter a command line or a design file gives is read by something.
#include <cctype>
#include <set>
#include <string>

namespace hic {

inline std::set<std::string> identifiers(const std::string& text) {
  const auto alnum = [&](std::size_t k) {
    return std::isalnum(static_cast<unsigned char>(text[k])) || text[k] == '_';
  };
  std::set<std::string> out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (std::isalpha(c) || c == '_') {
      std::size_t j = i;
      while (j < text.size() && alnum(j)) ++j;
      out.insert(text.substr(i, j - i));
      i = j;
    } else if (std::isdigit(c) || c == '.') {
      ++i;
      while (i < text.size() &&
             (alnum(i) || text[i] == '.' ||
              ((text[i] == '+' || text[i] == '-') && (text[i - 1] == 'e' || text[i - 1] == 'E')))) {
        ++i;
      }
    } else {
      ++i;
    }
  }
  return out;
}

}  // namespace hic
