#pragma once
// The one error vocabulary of hic-sim.
//
// InputError: something a user gave us is wrong. It carries where (file, JSON pointer,
// column in an expression) and what rule was broken; the CLI maps it to exit code 2.
// A simulation outcome (finished, stage timed out, solver failure) is a value, never an
// exception: see engine/outcome.h.  IoError: the machine refused (disk full, no permission);
// exit code 3.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace hic {

struct Location {
  std::string file;           // empty when the input did not come from a file
  std::string pointer;        // JSON pointer (RFC 6901) of the bad value, e.g. /stages/0/axes/1
  std::optional<int> column;  // 1-based column inside an expression string
};

inline std::string format_location(const Location& where) {
  std::string out;
  if (!where.file.empty()) out += where.file + ": ";
  if (!where.pointer.empty()) out += where.pointer + ": ";
  if (where.column) out += "column " + std::to_string(*where.column) + ": ";
  return out;
}

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::string message, Location where = {})
      : std::runtime_error(format_location(where) + message),
        message_(std::move(message)),
        where_(std::move(where)) {}

  const std::string& message() const { return message_; }
  const Location& where() const { return where_; }

  // The same error, placed inside a larger input: an expression error (column only)
  // re-thrown by the scenario loader with the file and JSON pointer of the string.
  InputError within(const std::string& file, const std::string& pointer) const {
    Location outer = where_;
    if (outer.file.empty()) outer.file = file;
    outer.pointer = pointer + outer.pointer;
    return InputError(message_, outer);
  }

 private:
  std::string message_;
  Location where_;
};

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hic
