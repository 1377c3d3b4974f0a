#include "engine/actuation_delay.h"

#include <algorithm>

namespace hic::engine {

ActuationDelay::ActuationDelay(int axes, int samples)
    : axes_(static_cast<std::size_t>(axes)),
      a_(static_cast<std::size_t>(samples) + 1, std::vector<double>(axes_, 0.0)),
      sensors_(static_cast<std::size_t>(samples) + 1) {
  for (auto& s : sensors_) s.x = s.v = s.F = std::vector<double>(axes_, 0.0);
}

ActuationDelay::Inputs ActuationDelay::shift(const double* a, const plants::Sensors& sensors) {
  const std::size_t n = a_.size();
  std::copy(a, a + axes_, a_[next_].begin());
  sensors_[next_].x.assign(sensors.x.begin(), sensors.x.end());
  sensors_[next_].v.assign(sensors.v.begin(), sensors.v.end());
  sensors_[next_].F.assign(sensors.F.begin(), sensors.F.end());
  // The oldest entry is the one after this one in the ring: written d samples ago.
  const std::size_t oldest = (next_ + 1) % n;
  next_ = oldest;
  return {a_[oldest].data(), &sensors_[oldest]};
}

}  // namespace hic::engine
