// Harness: guard, command and latch expressions (expr/expression.h, muparser): checked against
// the names a stage offers, then compiled and evaluated. Input: the expression text.
#include <string>
#include <vector>

#include "common/error.h"
#include "expr/expression.h"
#include "expr/symbol_table.h"
#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> names = {"t", "ts", "x1", "v1", "F1", "xm1", "K", "t0"};
  const std::string_view text = hic::fuzz::as_text(data, size);
  try {
    hic::expr::check_expression(text, names);
    hic::expr::SymbolTable symbols;
    for (const auto& name : names) symbols.define(name, 0.5);
    const hic::expr::Expression expression(text, symbols);
    (void)expression.evaluate();
  } catch (const hic::InputError&) {
  }
  return 0;
}
