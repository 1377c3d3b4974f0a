#pragma once
// The named values an expression can read: simulation time, parameters, latches, measured
// signals. Each name owns one double slot whose address never changes, so that compiled
// expressions bind it once (by pointer) and the simulation writes new values into it between
// evaluations without re-parsing anything.
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace hic::expr {

// Longest name a variable may have: muparser's identifier limit (MaxLenIdentifier in
// muParserDef.h, 2.3.3: 100); longer names make DefineVar throw. Checked equal in the .cpp.
inline constexpr std::size_t kMaxNameLength = 100;

// True for names an expression can use: a letter or '_' followed by letters, digits or '_'.
bool is_valid_name(std::string_view name);

// True for names the expression language keeps for itself: the constant `pi` and the
// function names (sin, clamp, ...). They cannot be variables.
bool is_reserved_name(std::string_view name);

class SymbolTable {
 public:
  // The slot of `name`, created if new, holding `initial` afterwards either way. Redefining a
  // name returns the same slot. Throws hic::InputError for an invalid or reserved name, or one
  // longer than kMaxNameLength.
  double* define(const std::string& name, double initial = 0.0);

  // The slot of `name`, or nullptr.
  double* find(std::string_view name) const;

  // All names, in the order they were first defined.
  std::vector<std::string> names() const;

  std::size_t size() const { return order_.size(); }

 private:
  // unique_ptr storage keeps each slot's address stable while the table grows or moves.
  std::map<std::string, std::unique_ptr<double>, std::less<>> slots_;
  std::vector<std::string> order_;
};

}  // namespace hic::expr
