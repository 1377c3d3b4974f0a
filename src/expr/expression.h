#pragma once
// A compiled expression of named values (muparser syntax, docs/expressions.md).
//
// The expression binds the slots of a SymbolTable by address: writing a new value into a slot
// changes the next evaluate() without re-parsing. The table must outlive the expression.
// Every error (syntax, unknown name) is raised by the constructor as hic::InputError whose
// Location.column is 1-based; evaluate() never throws and never allocates.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "expr/symbol_table.h"

namespace mu {
class Parser;
}

namespace hic::expr {

class Expression {
 public:
  // Compiles `text` against every name of `symbols` (as defined now) plus the constant pi.
  Expression(std::string_view text, const SymbolTable& symbols);
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;
  Expression(const Expression&) = delete;
  Expression& operator=(const Expression&) = delete;
  ~Expression();

  // The value for the slots' current contents. NaN and inf propagate (1/0 is inf).
  double evaluate() const;

  const std::string& text() const { return text_; }

  // The variables the expression reads, sorted (not pi).
  const std::vector<std::string>& used_names() const { return used_; }

 private:
  std::string text_;
  std::unique_ptr<mu::Parser> parser_;  // behind a pointer: muparser keeps self-references
  std::vector<std::string> used_;
};

// Validates `text` as if compiled against a table holding `names` (e.g. from
// scenario::symbols_for; "pi" in the list is accepted and means the constant). Throws the
// same hic::InputError the Expression constructor would.
void check_expression(std::string_view text, const std::vector<std::string>& names);

}  // namespace hic::expr
