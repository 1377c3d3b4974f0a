#include "expr/parser_setup.h"

#include <muParser.h>

#include <numbers>

#include "common/error.h"
#include "expr/parse_error.h"

namespace hic::expr {

namespace {

// clamp(x, lo, hi): lo below lo, hi above hi (hi wins when lo > hi); NaN stays NaN.
double clamp3(double x, double lo, double hi) {
  if (x < lo) x = lo;
  if (x > hi) x = hi;
  return x;
}

// step(x): the Heaviside step with step(0) = 1.
double step1(double x) {
  return x >= 0.0 ? 1.0 : 0.0;
}

// The position of the first '=' that is not part of ==, <=, >= or != , or npos. muparser
// treats a lone '=' (and +=, -=, ...) as assignment, which would write into the caller's
// variables: expressions only read.
std::size_t find_assignment(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '=') continue;
    const bool part_of_compare_after =
        i > 0 && std::string_view("=<>!").find(text[i - 1]) != std::string_view::npos;
    const bool part_of_compare_before = i + 1 < text.size() && text[i + 1] == '=';
    if (part_of_compare_before) {
      ++i;  // skip the second character of ==
      continue;
    }
    if (!part_of_compare_after) return i;
  }
  return std::string_view::npos;
}

// The first ',' outside every parenthesis: muparser reads "1, 2" as two results.
std::size_t find_top_level_comma(std::string_view text) {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '(') ++depth;
    if (text[i] == ')') --depth;
    if (text[i] == ',' && depth <= 0) return i;
  }
  return std::string_view::npos;
}

Location at_column(std::size_t index) {
  return Location{{}, {}, static_cast<int>(index) + 1};
}

}  // namespace

void configure(mu::Parser& parser) {
  parser.ClearConst();
  parser.DefineConst(std::string(kPiName), std::numbers::pi);
  parser.DefineFun("clamp", clamp3);
  parser.DefineFun("step", step1);
}

const mu::Parser& configured_parser() {
  static const mu::Parser prototype = [] {
    mu::Parser parser;
    configure(parser);
    return parser;
  }();
  return prototype;
}

const std::vector<std::string>& function_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : configured_parser().GetFunDef()) out.push_back(entry.first);
    return out;  // GetFunDef is a std::map: already sorted
  }();
  return names;
}

void compile(mu::Parser& parser, std::string_view text, const std::vector<std::string>& names) {
  if (const auto at = find_assignment(text); at != std::string_view::npos) {
    throw InputError("'=' is not allowed: expressions cannot assign (compare with '==')",
                     at_column(at));
  }
  try {
    parser.SetExpr(std::string(text));
    parser.Eval();  // muparser parses lazily: parse now
  } catch (const mu::ParserError& error) {
    throw translate_parse_error(error, text, names);
  }
  if (parser.GetNumResults() != 1) {
    const auto at = find_top_level_comma(text);
    throw InputError("unexpected ',': commas only separate the arguments of a function",
                     at == std::string_view::npos ? Location{} : at_column(at));
  }
}

}  // namespace hic::expr
