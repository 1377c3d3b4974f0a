// Harness: the impedance language (algebra/impedance_parser.h) and what check-duality does with
// a parsed impedance (classification, duality). Input: the expression text.
#include <map>
#include <string>

#include "algebra/duality.h"
#include "algebra/impedance_parser.h"
#include "common/error.h"
#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::map<std::string, double, std::less<>> parameters = {
      {"M", 2.0}, {"B", 30.0}, {"K", 400.0}, {"Ke", 2000.0}, {"w", 6.0}, {"zero", 0.0}};
  try {
    const hic::Rational z = hic::parse_impedance(hic::fuzz::as_text(data, size), parameters);
    (void)hic::check_duality(z, z, hic::ControlMode::Position);
  } catch (const hic::InputError&) {
  }
  return 0;
}
