#pragma once
// A one-DOF sampled-data port from impedance texts, for the sampled-data tests.
#include <string>

#include "algebra/impedance_parser.h"
#include "analysis/sampled_data.h"

namespace hic::analysis::test {

inline SampledPort port(const std::string& ze, const std::string& zm, ControlMode mode,
                        double rate, double m_r = 1.0) {
  SampledPort p;
  p.robot_mass = m_r;
  p.Ze = parse_impedance(ze, {});
  p.Zm = parse_impedance(zm, {});
  p.zm_text = zm;
  p.mode = mode;
  p.sample_rate = rate;
  return p;
}

}  // namespace hic::analysis::test
