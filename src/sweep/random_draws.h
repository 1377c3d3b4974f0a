#pragma once
// Random parameter values that depend only on (seed, sample, parameter), never on the order
// or the thread in which variants run: a counter-based generator (SplitMix64 of the three
// combined) instead of a stream. Latin hypercube sampling permutes each parameter's strata
// once, from the seed, before any variant runs.
#include <cstdint>
#include <vector>

#include "sweep/sweep_spec.h"

namespace hic::sweep {

// A uniform number in (0, 1), from (seed, sample, stream).
double counter_uniform(std::uint64_t seed, std::uint64_t sample, std::uint64_t stream);

class RandomDraws {
 public:
  explicit RandomDraws(const RandomBlock& block);
  // The value of parameter p (index into block.parameters) in sample r.
  double value(std::size_t p, std::int64_t r) const;

 private:
  const RandomBlock* block_;
  std::vector<std::vector<std::uint32_t>> strata_;  // Latin hypercube: stratum of sample r, per p
};

}  // namespace hic::sweep
