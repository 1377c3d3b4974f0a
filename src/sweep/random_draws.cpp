#include "sweep/random_draws.h"

#include <cmath>
#include <numeric>

namespace hic::sweep {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The standard normal quantile Phi^-1(u), Acklam's rational approximation (relative error
// below 1.2e-9 over (0, 1)), so that a normal draw is a monotone map of one uniform and Latin
// hypercube strata carry over to it.
double normal_quantile(double u) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double low = 0.02425;
  if (u < low || u > 1 - low) {
    const double q = std::sqrt(-2 * std::log(u < low ? u : 1 - u));
    const double x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
                     ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    return u < low ? x : -x;
  }
  const double q = u - 0.5;
  const double r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

}  // namespace

double counter_uniform(std::uint64_t seed, std::uint64_t sample, std::uint64_t stream) {
  const std::uint64_t bits = splitmix64(splitmix64(splitmix64(seed) ^ sample) ^ (stream + 1));
  // 53 random bits, shifted by half a step so that neither 0 nor 1 occurs.
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
}

RandomDraws::RandomDraws(const RandomBlock& block) : block_(&block) {
  if (!block.latin_hypercube) return;
  const auto n = static_cast<std::uint32_t>(block.samples);
  for (std::size_t p = 0; p < block.parameters.size(); ++p) {
    std::vector<std::uint32_t> strata(n);
    std::iota(strata.begin(), strata.end(), 0U);
    // Fisher-Yates with the counter generator on a stream of its own (high bit set).
    for (std::uint32_t i = n; i > 1; --i) {
      const double u = counter_uniform(block.seed, i, (1ULL << 62) + p);
      const auto j = static_cast<std::uint32_t>(u * i);
      std::swap(strata[i - 1], strata[j < i ? j : i - 1]);
    }
    strata_.push_back(std::move(strata));
  }
}

double RandomDraws::value(std::size_t p, std::int64_t r) const {
  const RandomParameter& param = block_->parameters[p];
  const auto sample = static_cast<std::uint64_t>(r);
  double u = counter_uniform(block_->seed, sample, p);
  if (block_->latin_hypercube) {
    u = (strata_[p][sample] + u) / static_cast<double>(block_->samples);
  }
  switch (param.law) {
    case RandomParameter::Law::Uniform:
      return param.a + u * (param.b - param.a);
    case RandomParameter::Law::LogUniform:
      return std::exp(std::log(param.a) + u * (std::log(param.b) - std::log(param.a)));
    case RandomParameter::Law::Normal:
      return param.a + param.b * normal_quantile(u);
  }
  return 0.0;
}

}  // namespace hic::sweep
