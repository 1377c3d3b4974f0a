#pragma once
// The impedance DSL: "M*s + B + K/s", "m*k*s/(m*s + k)", "M*s + B*(s + w)^2/(s^2 + w^2)".
// Grammar and errors: docs/impedance-dsl.md.
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "algebra/rational.h"

namespace hic {

// Largest |n| accepted in x^n: beyond it coefficients of physical impedances overflow.
inline constexpr int kMaxImpedanceExponent = 32;

// Largest degree of the numerator or denominator of any intermediate or final result: every
// reduction finds all roots with a dense companion-matrix eigenproblem (O(n^3) time, O(n^2)
// memory), and no physical impedance of the HIC paper comes near it. "(s^32 + 1)^32" (degree
// 1024) is refused at its '^'. Coefficient lists obey the same cap.
inline constexpr int kMaxImpedanceDegree = 64;

// Deepest nesting of parentheses: the parser is recursive descent, one stack frame chain per
// '(' level; a limit keeps "((((...s...))))" with 10^5 levels an input error, not a crash.
inline constexpr int kMaxImpedanceNesting = 100;

// Parses an expression in s over named parameters into one Rational: the arithmetic is exact
// polynomial arithmetic on coefficients; common factors are cancelled once, at the end
// (Rational::reduced()). `s` and `pi` are reserved names and never looked up in `parameters`.
// Throws InputError with Location::column (1-based) at the offending token.
Rational parse_impedance(std::string_view text,
                         const std::map<std::string, double, std::less<>>& parameters);

// num/den from coefficient lists, highest power first (MATLAB, python-control), reduced.
// Throws InputError for an empty list, a non-finite coefficient, or an all-zero denominator.
Rational from_coefficients(const std::vector<double>& num_desc,
                           const std::vector<double>& den_desc);

}  // namespace hic
