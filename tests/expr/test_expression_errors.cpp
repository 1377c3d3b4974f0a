// Error messages and columns of the expression compiler (Expression and check_expression).
#include <gtest/gtest.h>

#include "common/error.h"
#include "expr/expression.h"
#include "expr/symbol_table.h"

namespace hic::expr {
namespace {

struct Failure {
  std::string message;
  std::optional<int> column;
};

Failure failure_of(const std::string& text, const std::vector<std::string>& names) {
  try {
    check_expression(text, names);
  } catch (const InputError& e) {
    return {e.message(), e.where().column};
  }
  ADD_FAILURE() << "'" << text << "' compiled";
  return {};
}

const std::vector<std::string> kNames{"t", "ts", "F1", "x1", "Kp"};

TEST(ExpressionErrors, UnknownNameHasColumnAndSuggestion) {
  const Failure f = failure_of("F3 + 1", kNames);
  EXPECT_EQ(f.message, "unknown name 'F3' (did you mean 'F1'?)");
  EXPECT_EQ(f.column, 1);

  const Failure g = failure_of("x1 + 2*Kx", kNames);
  EXPECT_EQ(g.message, "unknown name 'Kx' (did you mean 'Kp'?)");
  EXPECT_EQ(g.column, 8);

  const Failure h = failure_of("x1 + banana", kNames);
  EXPECT_EQ(h.message, "unknown name 'banana'");
  EXPECT_EQ(h.column, 6);
}

TEST(ExpressionErrors, MuparserDefaultConstantsAreNotNames) {
  EXPECT_EQ(failure_of("_pi", kNames).message, "unknown name '_pi' (did you mean 'pi'?)");
  EXPECT_EQ(failure_of("2*e", kNames).column, 3);
}

TEST(ExpressionErrors, UnknownFunctionSuggestsAFunction) {
  const Failure f = failure_of("1 + sqrtt(t)", kNames);
  EXPECT_EQ(f.message, "unknown function 'sqrtt' (did you mean 'sqrt'?)");
  EXPECT_EQ(f.column, 5);
}

TEST(ExpressionErrors, FunctionWithoutParentheses) {
  const Failure f = failure_of("2*sin t", kNames);
  EXPECT_EQ(f.message, "function 'sin' needs its arguments in parentheses: sin(...)");
  EXPECT_EQ(f.column, 3);
}

TEST(ExpressionErrors, SyntaxErrorsPointAtTheRightColumn) {
  struct Expect {
    const char* text;
    const char* message;
    std::optional<int> column;
  };
  const std::vector<Expect> cases = {
      {"1 +* 2", "unexpected operator '*'", 4},
      {"x1 + 2 +", "expected an operand after '+'", 8},
      {"x1 *  ", "expected an operand after '*'", 4},
      {"2*sin(x1", "'(' is never closed", 6},
      {"(x1 + (t)", "'(' is never closed", 1},
      {"x1)", "unexpected ')'", 3},
      {"2 3", "unexpected number '3' (is an operator missing before it?)", 3},
      {"3x1", "unexpected name 'x1' (is an operator missing before it?)", 2},
      {"x1 # 2", "unexpected character '#'", 4},
      {"t, 2", "unexpected ',': commas only separate the arguments of a function", 2},
      {"x1 = 2", "'=' is not allowed: expressions cannot assign (compare with '==')", 4},
      {"x1 += 2", "'=' is not allowed: expressions cannot assign (compare with '==')", 5},
      {"sin()", "too few arguments for 'sin'", 5},
      {"sin(1, 2)", "too many arguments for 'sin'", 9},
      {"x1 : 2", "':' without a '?' before it", 4},
      {"1 ? 2 : 3 : 4", "':' without a '?' before it", 11},
      {"\"text\"", "text strings are not allowed in expressions", 7},
      {"", "the expression is empty", std::nullopt},
      {"   ", "the expression is empty", std::nullopt},
  };
  for (const auto& c : cases) {
    const Failure f = failure_of(c.text, kNames);
    EXPECT_EQ(f.message, c.message) << "'" << c.text << "'";
    EXPECT_EQ(f.column, c.column) << "'" << c.text << "'";
  }
}

TEST(ExpressionErrors, ComparisonsAreNotMistakenForAssignment) {
  EXPECT_NO_THROW(check_expression("(x1 == 1) + (x1 != 1) + (x1 <= 1) + (x1 >= 1)", kNames));
}

TEST(ExpressionErrors, TernaryWithoutElse) {
  const Failure f = failure_of("x1 > 0 ? 1", kNames);
  EXPECT_EQ(f.message, "'?' without its ':' (write: condition ? value_if_true : value_if_false)");
}

TEST(ExpressionErrors, ConstructorRaisesTheSameErrorAsTheCheck) {
  SymbolTable table;
  for (const auto& name : kNames) table.define(name);
  try {
    Expression("F3 + 1", table);
    FAIL() << "compiled";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "unknown name 'F3' (did you mean 'F1'?)");
    EXPECT_EQ(e.where().column, 1);
    EXPECT_EQ(std::string(e.what()), "column 1: unknown name 'F3' (did you mean 'F1'?)");
  }
}

TEST(ExpressionErrors, PlacedInsideAScenarioFile) {
  try {
    check_expression("x1 + Kx", kNames);
    FAIL() << "compiled";
  } catch (const InputError& e) {
    const InputError placed = e.within("peg.json", "/stages/0/axes/1/command/x");
    EXPECT_EQ(std::string(placed.what()),
              "peg.json: /stages/0/axes/1/command/x: column 6: unknown name 'Kx' (did you mean "
              "'Kp'?)");
  }
}

// Issue 14, classes 2 and 9: muparser's limits (muParserDef.h, 2.3.3: 100 characters per
// name, 20,000 per expression) are InputErrors that state them; none escapes as mu::ParserError.
TEST(ExpressionErrors, MuparserLimitsAreStatedCorrectly) {
  const Failure name = failure_of(std::string(kMaxNameLength + 1, 'a') + " + 1", kNames);
  EXPECT_EQ(name.message, "a name is longer than 100 characters");
  std::string long_text = "1";
  while (long_text.size() <= 20'000) long_text += "+1";
  const Failure text = failure_of(long_text, kNames);
  EXPECT_EQ(text.message, "the expression is longer than 20000 characters");
}

TEST(ExpressionErrors, ALongVariableNameIsAnInputErrorNotAParserError) {
  const std::string long_name(kMaxNameLength + 1, 'v');
  SymbolTable table;
  EXPECT_THROW(table.define(long_name), InputError);
  EXPECT_NO_THROW(table.define(std::string(kMaxNameLength, 'v')));
  // check_expression defines its names itself: the same rule.
  EXPECT_THROW(check_expression("t", {"t", long_name}), InputError);
}

TEST(ExpressionErrors, DeepParenthesesDoNotCrash) {
  const std::string deep = std::string(9'000, '(') + "t" + std::string(9'000, ')');
  EXPECT_NO_THROW(check_expression(deep, kNames));
}

}  // namespace
}  // namespace hic::expr
