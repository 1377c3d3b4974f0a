#include "expr/expression.h"

#include <muParser.h>

#include "common/error.h"
#include "expr/parse_error.h"
#include "expr/parser_setup.h"

namespace hic::expr {

namespace {

std::vector<std::string> used_variables(mu::Parser& parser, std::string_view text,
                                        const std::vector<std::string>& names) {
  std::vector<std::string> used;
  try {
    for (const auto& entry : parser.GetUsedVar()) used.push_back(entry.first);
  } catch (const mu::ParserError& error) {
    throw translate_parse_error(error, text, names);
  }
  return used;  // a std::map's keys: sorted
}

}  // namespace

Expression::Expression(std::string_view text, const SymbolTable& symbols)
    : text_(text), parser_(std::make_unique<mu::Parser>(configured_parser())) {
  const std::vector<std::string> names = symbols.names();
  try {
    for (const auto& name : names) parser_->DefineVar(name, symbols.find(name));
  } catch (const mu::ParserError& error) {
    // SymbolTable::define keeps names within muparser's rules; this is the net under it.
    throw InputError("cannot use the name '" + error.GetToken() +
                     "' in an expression: " + translate_parse_error(error, "", names).message());
  }
  // GetUsedVar parses (undefined names allowed) and leaves muparser to parse again on the
  // next Eval: ask it first, then compile() parses once more and reports any error.
  std::vector<std::string> used;
  try {
    parser_->SetExpr(text_);
    for (const auto& entry : parser_->GetUsedVar()) used.push_back(entry.first);  // sorted
  } catch (const mu::ParserError&) {
    compile(*parser_, text_, names);  // throws the error as every expression reports it
    used = used_variables(*parser_, text_, names);
  }
  compile(*parser_, text_, names);
  used_ = std::move(used);
}

Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;
Expression::~Expression() = default;

double Expression::evaluate() const {
  return parser_->Eval();
}

void check_expression(std::string_view text, const std::vector<std::string>& names) {
  SymbolTable table;
  for (const auto& name : names) {
    if (name != kPiName) table.define(name);
  }
  const Expression compiled(text, table);
}

}  // namespace hic::expr
