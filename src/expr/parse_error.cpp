#include "expr/parse_error.h"

#include <muParser.h>

#include <algorithm>

#include "common/did_you_mean.h"
#include "expr/parser_setup.h"
#include "expr/symbol_table.h"

namespace hic::expr {

namespace {

// muparser positions are 0-based and may point one past the end (it appends a blank to the
// formula): clamp to [1, size + 1].
std::optional<int> column_of(int position, std::string_view text) {
  if (position < 0) return std::nullopt;
  return std::min(position, static_cast<int>(text.size())) + 1;
}

bool is_function(std::string_view name) {
  const auto& functions = function_names();
  return std::find(functions.begin(), functions.end(), name) != functions.end();
}

bool followed_by_parenthesis(std::string_view text, std::size_t end) {
  const auto next = text.find_first_not_of(" \t", end);
  return next != std::string_view::npos && text[next] == '(';
}

// muparser reports an unknown identifier, and any character it cannot read, as an
// "unassignable token".
std::string unknown_token(const std::string& token, int position, std::string_view text,
                          const std::vector<std::string>& names) {
  if (!is_valid_name(token)) {
    const char c = token.empty() ? ' ' : token.front();
    return std::string("unexpected character '") + c + "'";
  }
  if (is_function(token)) {
    return "function '" + token + "' needs its arguments in parentheses: " + token + "(...)";
  }
  const std::size_t end = static_cast<std::size_t>(std::max(position, 0)) + token.size();
  if (followed_by_parenthesis(text, end)) {
    return "unknown function '" + token + "'" + did_you_mean(token, function_names());
  }
  std::vector<std::string> candidates = names;
  candidates.emplace_back(kPiName);
  return "unknown name '" + token + "'" + did_you_mean(token, candidates);
}

// The last character before the end that is not blank, for "expected an operand after '+'".
std::optional<std::size_t> last_visible(std::string_view text) {
  const auto at = text.find_last_not_of(" \t");
  if (at == std::string_view::npos) return std::nullopt;
  return at;
}

InputError unexpected_end(std::string_view text) {
  const auto at = last_visible(text);
  if (at && std::string_view("+-*/^<>=&|?:,(").find(text[*at]) != std::string_view::npos) {
    return InputError(std::string("expected an operand after '") + text[*at] + "'",
                      Location{{}, {}, static_cast<int>(*at) + 1});
  }
  return InputError("the expression ends too early",
                    Location{{}, {}, static_cast<int>(text.size()) + 1});
}

// The innermost '(' still open at the end of the text.
std::optional<std::size_t> unclosed_parenthesis(std::string_view text) {
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '(') open.push_back(i);
    if (text[i] == ')' && !open.empty()) open.pop_back();
  }
  if (open.empty()) return std::nullopt;
  return open.back();
}

std::string message_for(const mu::ParserError& error, std::string_view text,
                        const std::vector<std::string>& names) {
  const std::string& token = error.GetToken();
  switch (error.GetCode()) {
    case mu::ecUNEXPECTED_OPERATOR:
      return "unexpected operator '" + token + "'";
    case mu::ecUNASSIGNABLE_TOKEN:
      return unknown_token(token, error.GetPos(), text, names);
    case mu::ecUNEXPECTED_ARG_SEP:
      return "unexpected ','";
    case mu::ecUNEXPECTED_ARG:
      return "unexpected argument";
    case mu::ecUNEXPECTED_VAL:
      return "unexpected number '" + token + "' (is an operator missing before it?)";
    case mu::ecUNEXPECTED_VAR:
      return "unexpected name '" + token + "' (is an operator missing before it?)";
    case mu::ecUNEXPECTED_FUN:
      return "unexpected function '" + token + "' (is an operator missing before it?)";
    case mu::ecUNEXPECTED_PARENS:
      return "unexpected '" + token + "'";
    case mu::ecMISSING_PARENS:
      return "missing ')'";
    case mu::ecTOO_MANY_PARAMS:
      return "too many arguments for '" + token + "'";
    case mu::ecTOO_FEW_PARAMS:
      return "too few arguments for '" + token + "'";
    case mu::ecUNEXPECTED_STR:
    case mu::ecSTRING_EXPECTED:
    case mu::ecUNTERMINATED_STRING:
    case mu::ecSTR_RESULT:
      return "text strings are not allowed in expressions";
    case mu::ecVAL_EXPECTED:
      return "expected a number";
    case mu::ecEMPTY_EXPRESSION:
      return "the expression is empty";
    case mu::ecUNEXPECTED_CONDITIONAL:
      return "unexpected '?'";
    case mu::ecMISSING_ELSE_CLAUSE:
      return "'?' without its ':' (write: condition ? value_if_true : value_if_false)";
    case mu::ecMISPLACED_COLON:
      return "':' without a '?' before it";
    case mu::ecIDENTIFIER_TOO_LONG:
      return "a name is longer than " + std::to_string(mu::MaxLenIdentifier) + " characters";
    case mu::ecEXPRESSION_TOO_LONG:
      return "the expression is longer than " + std::to_string(mu::MaxLenExpression) +
             " characters";
    case mu::ecINVALID_CHARACTERS_FOUND:
      return "the expression contains a non-printable character";
    default:
      return "malformed expression";
  }
}

}  // namespace

InputError translate_parse_error(const mu::ParserError& error, std::string_view text,
                                 const std::vector<std::string>& names) {
  if (error.GetCode() == mu::ecUNEXPECTED_EOF) return unexpected_end(text);
  if (error.GetCode() == mu::ecMISSING_PARENS) {
    if (const auto open = unclosed_parenthesis(text)) {
      return InputError("'(' is never closed", Location{{}, {}, static_cast<int>(*open) + 1});
    }
  }
  Location where;
  // muparser's internal-error position is not meaningful.
  if (error.GetCode() != mu::ecINTERNAL_ERROR) where.column = column_of(error.GetPos(), text);
  if (error.GetCode() == mu::ecMISPLACED_COLON && error.GetPos() > 0) {
    // reported just past the ':'
    const auto colon = text.rfind(':', static_cast<std::size_t>(error.GetPos()));
    if (colon != std::string_view::npos) where.column = static_cast<int>(colon) + 1;
  }
  return InputError(message_for(error, text, names), where);
}

}  // namespace hic::expr
