#include "expr/symbol_table.h"

#include <muParserDef.h>

#include <algorithm>

#include "common/error.h"
#include "expr/parser_setup.h"

namespace hic::expr {

static_assert(kMaxNameLength == static_cast<std::size_t>(mu::MaxLenIdentifier),
              "expr::kMaxNameLength must be muparser's identifier limit");

namespace {

bool is_name_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

bool is_name_char(char c) {
  return is_name_start(c) || (c >= '0' && c <= '9');
}

}  // namespace

bool is_valid_name(std::string_view name) {
  return !name.empty() && is_name_start(name.front()) &&
         std::all_of(name.begin(), name.end(), is_name_char);
}

bool is_reserved_name(std::string_view name) {
  if (name == kPiName) return true;
  const auto& functions = function_names();
  return std::find(functions.begin(), functions.end(), name) != functions.end();
}

double* SymbolTable::define(const std::string& name, double initial) {
  if (name.size() > kMaxNameLength) {
    throw InputError("name '" + name.substr(0, 20) + "...' has " + std::to_string(name.size()) +
                     " characters; at most " + std::to_string(kMaxNameLength) + " are allowed");
  }
  if (!is_valid_name(name)) {
    throw InputError("invalid name '" + name +
                     "': a name starts with a letter or '_' and contains only letters, digits "
                     "and '_'");
  }
  if (is_reserved_name(name)) {
    throw InputError("name '" + name + "' is reserved by the expression language (" +
                     (name == kPiName ? "the constant pi" : "a function") + ")");
  }
  auto [it, inserted] = slots_.try_emplace(name);
  if (inserted) {
    it->second = std::make_unique<double>();
    order_.push_back(name);
  }
  *it->second = initial;
  return it->second.get();
}

double* SymbolTable::find(std::string_view name) const {
  const auto it = slots_.find(name);
  return it == slots_.end() ? nullptr : it->second.get();
}

std::vector<std::string> SymbolTable::names() const {
  return order_;
}

}  // namespace hic::expr
