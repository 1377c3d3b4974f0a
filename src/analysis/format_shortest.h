#pragma once
// A double as a trace writes it: the shortest text that reads back to the same value
// (std::to_chars), e.g. "0.1", "1e-09", "nan", "-inf".
#include <charconv>
#include <string>

namespace hic {

inline std::string format_shortest(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace hic
