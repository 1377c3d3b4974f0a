#include "expr/expression.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "alloc_counter.h"
#include "common/error.h"

namespace hic::expr {
namespace {

// muparser may evaluate a^2 as a*a or pow, and fold constants in another order than the
// C++ reference: a few ulp.
constexpr int kUlps = 4;

::testing::AssertionResult near_ulps(double expected, double actual) {
  if (std::isnan(expected) && std::isnan(actual)) return ::testing::AssertionSuccess();
  if (expected == actual) return ::testing::AssertionSuccess();
  const double tolerance = kUlps * std::numeric_limits<double>::epsilon() *
                           std::max(std::abs(expected), std::abs(actual));
  if (std::abs(expected - actual) <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected " << expected << ", got " << actual;
}

struct Case {
  const char* text;
  std::function<double(double, double, double)> reference;
};

TEST(Expression, MatchesCxxArithmetic) {
  const std::vector<Case> cases = {
      {"a + b*c - a/c", [](double a, double b, double c) { return a + b * c - a / c; }},
      {"(a + b)*(c - a)", [](double a, double b, double c) { return (a + b) * (c - a); }},
      {"-a^2", [](double a, double, double) { return -(a * a); }},
      {"2^3^2", [](double, double, double) { return 512.0; }},
      {"a*-b", [](double a, double b, double) { return a * -b; }},
      {"sin(a)*cos(b) + tan(c/10)",
       [](double a, double b, double c) { return std::sin(a) * std::cos(b) + std::tan(c / 10); }},
      {"exp(-c*c) + sqrt(abs(b))",
       [](double, double b, double c) { return std::exp(-c * c) + std::sqrt(std::abs(b)); }},
      {"ln(abs(a)+1) + log(2) + log10(100) + log2(8)",
       [](double a, double, double) {
         return std::log(std::abs(a) + 1) + std::log(2.0) + 2.0 + 3.0;
       }},
      {"atan2(a, b) + atan(c) + sinh(a/5) + tanh(b)",
       [](double a, double b, double c) {
         return std::atan2(a, b) + std::atan(c) + std::sinh(a / 5) + std::tanh(b);
       }},
      {"min(a, b, c) + max(a, b) + sum(a, b, c) + avg(a, c)",
       [](double a, double b, double c) {
         return std::min({a, b, c}) + std::max(a, b) + (a + b + c) + (a + c) / 2;
       }},
      {"a < b ? a : b", [](double a, double b, double) { return a < b ? a : b; }},
      {"(a >= b) + (a <= c) + (a == a) + (a != b)",
       [](double a, double b, double c) {
         return double(a >= b) + double(a <= c) + 1.0 + double(a != b);
       }},
      {"a > 0 && b > 0 || c > 0",
       [](double a, double b, double c) { return double((a > 0 && b > 0) || c > 0); }},
      {"clamp(a, -1, 1) + step(b) + sign(c) + rint(c)",
       [](double a, double b, double c) {
         return std::clamp(a, -1.0, 1.0) + (b >= 0 ? 1.0 : 0.0) + double((c > 0) - (c < 0)) +
                std::floor(c + 0.5);  // muparser's rint rounds halves up
       }},
      {"2*pi*a", [](double a, double, double) { return 2 * std::numbers::pi * a; }},
      {"1.5e-3*a + .5", [](double a, double, double) { return 1.5e-3 * a + 0.5; }},
  };
  SymbolTable table;
  double* a = table.define("a");
  double* b = table.define("b");
  double* c = table.define("c");
  std::mt19937_64 random(20240611);
  for (const auto& test : cases) {
    const Expression expression(test.text, table);
    for (int k = 0; k < 50; ++k) {
      *a = static_cast<double>(random() % 2001) / 100.0 - 10.0;
      *b = static_cast<double>(random() % 2001) / 100.0 - 10.0;
      *c = static_cast<double>(random() % 2001) / 100.0 + 0.5;
      EXPECT_TRUE(near_ulps(test.reference(*a, *b, *c), expression.evaluate()))
          << test.text << " at a=" << *a << " b=" << *b << " c=" << *c;
    }
  }
}

TEST(Expression, SpecialValuesPropagate) {
  SymbolTable table;
  table.define("x", 0.0);
  EXPECT_EQ(Expression("1/x", table).evaluate(), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(Expression("sqrt(x - 1)", table).evaluate()));
}

TEST(Expression, BoundVariablesChangeTheResultWithoutReparsing) {
  SymbolTable table;
  double* t = table.define("t", 0.0);
  double* k = table.define("k", 2.0);
  const Expression expression("k*t + 1", table);
  EXPECT_EQ(expression.evaluate(), 1.0);
  *t = 3.0;
  EXPECT_EQ(expression.evaluate(), 7.0);
  *k = -1.0;
  EXPECT_EQ(expression.evaluate(), -2.0);
  EXPECT_EQ(expression.text(), "k*t + 1");
}

TEST(Expression, UsedNamesListsOnlyTheVariablesRead) {
  SymbolTable table;
  table.define("t");
  table.define("x1");
  table.define("F1");
  const Expression expression("x1 + 2*pi*t", table);
  EXPECT_EQ(expression.used_names(), (std::vector<std::string>{"t", "x1"}));
}

TEST(Expression, IsMovableAndKeepsItsBindings) {
  SymbolTable table;
  double* x = table.define("x", 1.0);
  std::vector<Expression> expressions;
  for (int i = 0; i < 20; ++i) {
    std::string text = "x + ";
    text += std::to_string(i);
    expressions.emplace_back(text, table);
  }
  *x = 10.0;
  for (int i = 0; i < 20; ++i) EXPECT_EQ(expressions[i].evaluate(), 10.0 + i);
  Expression moved = std::move(expressions.front());
  EXPECT_EQ(moved.evaluate(), 10.0);
}

TEST(Expression, EvaluationDoesNotAllocate) {
  SymbolTable table;
  double* x = table.define("x", 0.3);
  table.define("y", 0.7);
  const Expression expression("x < y ? clamp(sin(x)^2, 0, 1) : max(x, y, 1) + sum(x, y)", table);
  double sink = 0.0;
  const auto count = test::allocations_during([&] {
    for (int i = 0; i < 1000; ++i) {
      *x = i * 1e-3;
      sink += expression.evaluate();
    }
  });
  EXPECT_EQ(count, 0u);
  EXPECT_GT(sink, 0.0);
}

TEST(Expression, AssignmentIsRejectedAndLeavesTheVariableAlone) {
  SymbolTable table;
  double* x = table.define("x", 5.0);
  EXPECT_THROW(Expression("x = 2", table), InputError);
  EXPECT_EQ(*x, 5.0);
}

TEST(CheckExpression, AcceptsTheNamesGivenAndPi) {
  const std::vector<std::string> names{"t", "pi", "ts", "Kp", "x1"};
  EXPECT_NO_THROW(check_expression("Kp*(x1 - 0.01) + sin(2*pi*ts)", names));
  EXPECT_THROW(check_expression("Kp*x2", names), InputError);
  EXPECT_THROW(check_expression("ts", {"t", "pi"}), InputError);
}

}  // namespace
}  // namespace hic::expr
