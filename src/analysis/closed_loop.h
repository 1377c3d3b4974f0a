#pragma once
// The closed-loop transfer functions of one port (section III-C/D/E) and what a control
// engineer reads off them: poles, zeros, DC gain, the dominant poles' natural frequency and
// damping ratio, bandwidth. Sign convention of docs/paper-errata.md: F = Ze (v - v_e).
//   position (Norton):   v/v_m = Zm/(Zm+Ze) (eqs. 6, 14),  v/F_e = 1/(Zm+Ze) (eq. 14)
//   force (Thevenin):    F/F_m = Ze/(Zm+Ze) (eqs. 8, 19),  F/v_e = -Ze Zm/(Zm+Ze) (eq. 19),
//                        v/v_e = Ze/(Zm+Ze) (eq. 13, sign corrected)
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "algebra/duality.h"
#include "algebra/rational.h"

namespace hic::analysis {

struct TransferFunction {
  std::string name;      // "v/v_m", also the CSV column stem
  std::string equation;  // "eqs. 6, 14"
  std::string unit;      // of the gain: "1", "m/(N s)", "N s/m"
  Rational H;            // reduced
};

// The closed loops of a port in `mode`, in the order listed above.
std::vector<TransferFunction> port_transfer_functions(const Rational& Ze, const Rational& Zm,
                                                      ControlMode mode);

struct PoleInfo {
  std::complex<double> pole;       // rad/s
  double natural_frequency = 0.0;  // |p|, rad/s
  double damping_ratio = 0.0;      // -Re p / |p| (1 for a real stable pole, 0 undamped)
};

struct TransferAnalysis {
  TransferFunction tf;
  std::vector<std::complex<double>> poles;  // rad/s, roots of the reduced denominator
  std::vector<std::complex<double>> zeros;  // rad/s
  Limit dc_gain;                            // H(s -> 0)
  // The poles with the largest real part (slowest decay): one real pole or one conjugate
  // pair (both listed), within 1e-9 relative of each other.
  std::vector<PoleInfo> dominant;
  // Lowest omega with |H(j omega)| = |H(0)|/sqrt(2) (-3 dB), rad/s; empty when H(0) is 0 or
  // infinite or the response never falls 3 dB below it (up to 1e4 times the largest pole).
  std::optional<double> bandwidth;
};

TransferAnalysis analyze_transfer(const TransferFunction& tf);
PoleInfo pole_info(std::complex<double> p);

// The -3 dB bandwidth alone (see TransferAnalysis::bandwidth).
std::optional<double> bandwidth(const Rational& H);

}  // namespace hic::analysis
