#pragma once
// Two rational functions are the same function when they agree at points away from the poles
// of either; the points sample both half-planes and the imaginary axis.
#include <gtest/gtest.h>

#include <array>
#include <complex>

#include "algebra/rational.h"

namespace hic::test {

inline constexpr std::array<std::complex<double>, 5> kSamplePoints{
    std::complex<double>{0.3, 0.7}, {-0.45, 1.9}, {2.5, -0.6}, {0.0, 3.1}, {-3.7, -0.2}};

// Relative agreement; values computed by two orders of exact arithmetic differ by round-off.
inline ::testing::AssertionResult same_function(const Rational& a, const Rational& b,
                                                double tol = 1e-12) {
  for (const auto& s : kSamplePoints) {
    const std::complex<double> va = a(s), vb = b(s);
    if (std::abs(va - vb) > tol * std::max(1.0, std::abs(vb))) {
      return ::testing::AssertionFailure() << a.to_string() << " and " << b.to_string()
                                           << " differ at s = " << s << ": " << va << " vs " << vb;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace hic::test
