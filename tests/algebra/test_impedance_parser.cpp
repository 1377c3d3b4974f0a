#include "algebra/impedance_parser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "common/error.h"
#include "function_match.h"

namespace hic {
namespace {

using test::same_function;
using Parameters = std::map<std::string, double, std::less<>>;
const Rational s = Rational::s();

const Parameters kParameters{{"M", 2.0}, {"B", 30.0}, {"K", 400.0}, {"m", 0.5},  {"k", 1e4},
                             {"b", 3.0}, {"w", 60.0}, {"Kp", 1.0},  {"Be", 5.0}, {"Ke", 2e3}};

TEST(ImpedanceParser, PaperExamples) {
  const double M = 2.0, B = 30.0, K = 400.0, m = 0.5, k = 1e4, b = 3.0, w = 60.0;
  EXPECT_TRUE(same_function(parse_impedance("M*s + B + K/s", kParameters), M * s + B + K / s));
  EXPECT_TRUE(
      same_function(parse_impedance("m*k*s/(m*s + k)", kParameters), m * k * s / (m * s + k)));
  EXPECT_TRUE(same_function(parse_impedance("b + m*k*s/(m*s + k)", kParameters),
                            b + m * k * s / (m * s + k)));
  EXPECT_TRUE(same_function(parse_impedance("M*s + B*(s + w)^2/(s^2 + w^2)", kParameters),
                            M * s + B * (s + w) * (s + w) / (s * s + w * w)));
  EXPECT_TRUE(same_function(parse_impedance("m*s + b + k/s", kParameters), m * s + b + k / s));
}

TEST(ImpedanceParser, NumbersOperatorsAndPowers) {
  EXPECT_TRUE(same_function(parse_impedance("1e-3*s + .5", {}), 1e-3 * s + 0.5));
  EXPECT_TRUE(same_function(parse_impedance("2.5E+2 - 1.", {}), Rational::constant(249.0)));
  EXPECT_TRUE(same_function(parse_impedance("-s + +2", {}), 2.0 - s));
  EXPECT_TRUE(same_function(parse_impedance("-s^2", {}), -(s * s)));  // -(s^2), not (-s)^2
  EXPECT_TRUE(same_function(parse_impedance("s^-1", {}), 1.0 / s));
  EXPECT_TRUE(same_function(parse_impedance("(s + 1)^(-2)", {}), 1.0 / ((s + 1.0) * (s + 1.0))));
  EXPECT_TRUE(same_function(parse_impedance("(s+1)^(2)", {}), (s + 1.0) * (s + 1.0)));
  EXPECT_TRUE(same_function(parse_impedance("s^0", {}), Rational::constant(1.0)));
  EXPECT_TRUE(same_function(parse_impedance("2*pi*s", {}), 2.0 * std::numbers::pi * s));
  EXPECT_TRUE(same_function(parse_impedance(" ( ( s ) ) / 4 ", {}), s / 4.0));
  EXPECT_TRUE(same_function(parse_impedance("1/2/s", {}), 0.5 / s));  // left-associative
  EXPECT_TRUE(same_function(parse_impedance("s - 1 - 1", {}), s - 2.0));
}

TEST(ImpedanceParser, ResultIsReduced) {
  const Rational z = parse_impedance("s*(s + 1)/(s*(s + 2))", {});
  EXPECT_EQ(z.num().degree(), 1);
  EXPECT_EQ(z.den().degree(), 1);
  EXPECT_EQ(z.den().leading_coefficient(), 1.0);
  EXPECT_TRUE(parse_impedance("s - s", {}).is_zero());
}

TEST(ImpedanceParser, CoefficientLists) {
  // {1, 3, 2}/{1, 0} = (s^2 + 3 s + 2)/s, highest power first.
  EXPECT_TRUE(same_function(from_coefficients({1, 3, 2}, {1, 0}), (s * s + 3.0 * s + 2.0) / s));
  EXPECT_TRUE(same_function(from_coefficients({2}, {0, 0, 4}), Rational::constant(0.5)));
}

void expect_coefficient_error(const std::vector<double>& num, const std::vector<double>& den,
                              const std::string& message) {
  try {
    from_coefficients(num, den);
    FAIL() << "no exception for " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), message);
  }
}

TEST(ImpedanceParser, CoefficientListErrors) {
  expect_coefficient_error({}, {1}, "numerator coefficient list is empty");
  expect_coefficient_error({1}, {}, "denominator coefficient list is empty");
  expect_coefficient_error({1}, {0, 0}, "denominator coefficients are all zero");
  expect_coefficient_error({1, std::nan(""), 2}, {1},
                           "numerator coefficient [1] (of s^1) is nan; coefficients must be "
                           "finite");
}

struct BadInput {
  std::string text;
  std::string message;
  int column;
};

class ImpedanceParserError : public ::testing::TestWithParam<BadInput> {};

TEST_P(ImpedanceParserError, MessageAndColumn) {
  const BadInput& bad = GetParam();
  try {
    parse_impedance(bad.text, kParameters);
    FAIL() << "no exception for '" << bad.text << "'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), bad.message) << bad.text;
    ASSERT_TRUE(e.where().column.has_value()) << bad.text;
    EXPECT_EQ(*e.where().column, bad.column) << bad.text;
    EXPECT_EQ(std::string(e.what()), "column " + std::to_string(bad.column) + ": " + bad.message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Bad, ImpedanceParserError,
    ::testing::Values(
        BadInput{"M*s +", "expected an operand after '+'", 6},
        BadInput{"M*s + * B", "expected an operand after '+'", 7},
        BadInput{"()", "expected an operand after '('", 2},
        BadInput{"*s", "expected an operand at the start of the expression, found '*'", 1},
        BadInput{"M*(s + B", "unbalanced parenthesis: '(' at column 3 is never closed", 3},
        BadInput{"((s + 1)", "unbalanced parenthesis: '(' at column 1 is never closed", 1},
        BadInput{"M*s)", "unexpected ')'", 4}, BadInput{")", "unexpected ')'", 1},
        BadInput{"Kpp*s", "unknown parameter 'Kpp' (did you mean 'Kp'?)", 1},
        BadInput{"M*s + Zeta", "unknown parameter 'Zeta'", 7},
        BadInput{"s # 2", "unexpected character '#'", 3},
        BadInput{"2s", "expected an operator between '2' and 's'; write 2*s", 2},
        BadInput{"M s", "expected an operator between 'M' and 's'; write M*s", 3},
        BadInput{"(s+1)(s+2)", "expected an operator between ')' and '('; write )*(", 6},
        BadInput{"1/(s - s)", "division by an identically zero expression", 2},
        BadInput{"(s - s)^-1", "negative power of an identically zero expression", 8},
        BadInput{"", "empty expression", 1}, BadInput{"   ", "empty expression", 1},
        BadInput{"s^2.5", "exponent must be an integer (got '2.5')", 3},
        BadInput{"s^M", "exponent must be an integer (got 'M')", 3},
        BadInput{"s^(1+1)", "exponent must be an integer, such as 2 or (-1)", 5},
        BadInput{"s^", "expected an integer exponent after '^'", 3},
        BadInput{"s^2^3", "chained '^' is ambiguous; use parentheses, e.g. (s^2)^3", 4},
        BadInput{"s^40", "exponent 40 is too large (at most 32)", 3},
        BadInput{"1e*s", "malformed number '1e': the exponent after 'e' needs digits", 1},
        BadInput{"1e999", "number '1e999' is out of range", 1}));

TEST(ImpedanceParser, DidYouMean) {
  const Parameters p{{"Kp", 1.0}, {"Bd", 2.0}};
  try {
    parse_impedance("s + Kx*s", p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "column 5: unknown parameter 'Kx' (did you mean 'Kp'?)");
  }
}

TEST(ImpedanceParser, NonFiniteParameter) {
  const Parameters p{{"K", std::numeric_limits<double>::infinity()}};
  try {
    parse_impedance("s + K", p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "parameter 'K' = inf is not a finite number");
    EXPECT_EQ(e.where().column, 5);
  }
}

TEST(ImpedanceParser, ReservedNamesAreNotLookedUp) {
  // A parameter map holding "s" or "pi" does not change their meaning.
  const Parameters p{{"s", 5.0}, {"pi", 3.0}};
  EXPECT_TRUE(same_function(parse_impedance("s + pi", p), s + std::numbers::pi));
}

// Issue 14, class 1: nesting cannot exhaust the stack. Inputs are generated, not stored.
int rejected_column(const std::string& text) {
  try {
    parse_impedance(text, kParameters);
  } catch (const InputError& e) {
    return e.where().column.value_or(-1);
  }
  ADD_FAILURE() << "accepted";
  return 0;
}

// fuzz_impedance found it: the roots of this degree-33 ratio paired a complex zero with a pole
// without their conjugates, and building the cancelled factor threw std::invalid_argument out
// of parse_impedance. Now nothing is cancelled there and the value is the same function.
TEST(ImpedanceParserLimits, AnUnpairedComplexCancellationIsNotAnError) {
  const Rational z = parse_impedance("M^31*s-16/(s^32*s-pi/( 1) + 2)", kParameters);
  const std::complex<double> s0(0.3, 0.7);  // M = 2
  const std::complex<double> expected =
      std::pow(2.0, 31) * s0 - 16.0 / (std::pow(s0, 33) - std::numbers::pi + 2.0);
  EXPECT_LT(std::abs(z(s0) - expected), 1e-9 * std::abs(expected));
}

TEST(ImpedanceParserLimits, DeepParenthesesAreRefusedAtTheFirstTooDeepOne) {
  for (const std::size_t levels : {std::size_t{101}, std::size_t{100'000}}) {
    const std::string deep = std::string(levels, '(') + "s" + std::string(levels, ')');
    EXPECT_EQ(rejected_column(deep), kMaxImpedanceNesting + 1);
  }
  const std::string at_limit =
      std::string(kMaxImpedanceNesting, '(') + "s" + std::string(kMaxImpedanceNesting, ')');
  EXPECT_TRUE(same_function(parse_impedance(at_limit, kParameters), s));
}

TEST(ImpedanceParserLimits, AMillionSignsAreALoopNotARecursion) {
  // An even number of '-' is +s, an odd number -s.
  EXPECT_TRUE(same_function(parse_impedance(std::string(1'000'000, '-') + "s", kParameters), s));
  EXPECT_TRUE(
      same_function(parse_impedance(std::string(999'999, '-') + "s", kParameters), -1.0 * s));
  EXPECT_TRUE(same_function(parse_impedance("-+-s^2", kParameters), s * s));
}

// Class 4: no result above kMaxImpedanceDegree, refused at the operator that would exceed it.
TEST(ImpedanceParserLimits, DegreeIsCappedAtTheOperator) {
  EXPECT_EQ(rejected_column("(s^32 + 1)^32"), 11);
  EXPECT_EQ(rejected_column("s^32*s^32*s"), 10);
  EXPECT_EQ(rejected_column("1/(s^32*s^32*s)"), 13);
  EXPECT_EQ(rejected_column("s^32*s^32 + 1/s"), 11);
  const Rational z = parse_impedance("(s^32 + 1)*(s^32 - 1)", kParameters);
  EXPECT_EQ(z.num().degree(), kMaxImpedanceDegree);
  try {
    parse_impedance("(s^32 + 1)^32", kParameters);
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "the power has degree 1024; at most 64 is allowed");
  }
  // fuzz_impedance found it (a libFuzzer timeout): next to 7^32 the coefficients of s^32 and s
  // fall below Polynomial's relative tolerance, so degree() was 0 and the 32nd power (1025
  // coefficients, then a 672-degree root search) passed the cap. The cap counts what is stored.
  EXPECT_EQ(rejected_column("(7^32 +(s^32 + 1*s-3)^ 1)^32"), 26);
  EXPECT_EQ(rejected_column("(1e30 + s^3)^32"), 13);
  EXPECT_THROW(from_coefficients(std::vector<double>(kMaxImpedanceDegree + 2, 1.0), {1.0}),
               InputError);
  EXPECT_NO_THROW(from_coefficients(std::vector<double>(kMaxImpedanceDegree + 1, 1.0), {1.0}));
}

}  // namespace
}  // namespace hic
