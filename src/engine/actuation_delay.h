#pragma once
// A loop delay of d whole samples (scenario controller.delay_samples, docs/engine.md): the
// actuation held over [t_k, t_k+1] is the one computed from the measurements of sample k - d.
// The inner loop's inputs (the outer loop's a and the measurements it reads) are delayed
// together, so a port plant's u_k = m_r a_{k-d} + F_{k-d} (eq. 3) is the delayed actuation of
// the sampled-data analysis (analysis/sampled_data.h, SampledPort::delay_samples). Before the
// first d samples have been computed the delayed inputs are zero: no actuation (u = 0), as the
// analysis's delayed states start.
#include <cstddef>
#include <vector>

#include "plants/controlled_plant.h"

namespace hic::engine {

class ActuationDelay {
 public:
  ActuationDelay(int axes, int samples);
  // Stores this sample's inputs and returns those of `samples` samples ago (valid until the
  // next call).
  struct Inputs {
    const double* a;
    const plants::Sensors* sensors;
  };
  Inputs shift(const double* a, const plants::Sensors& sensors);

 private:
  std::size_t axes_;
  std::vector<std::vector<double>> a_;     // ring of d + 1 entries
  std::vector<plants::Sensors> sensors_;
  std::size_t next_ = 0;                   // the entry this sample writes
};

}  // namespace hic::engine
