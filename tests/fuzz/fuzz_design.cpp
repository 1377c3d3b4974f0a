// Harness: the design file reader (impedance_design/design_loader.h) and the evaluation of a
// few candidates (the free parameters' corners and centre, in detail: every constraint, the step response,
// the passivity test), JSON text in. Relative base scenarios resolve against the shipped
// scenarios/designs/ (HIC_FUZZ_DESIGN_DIR). Neither the whole grid nor the verification runs:
// the grid is the same evaluation repeated, and the simulation has harnesses of its own.
#include <cstdint>
#include <vector>

#include "common/error.h"
#include "fuzz_entry.h"
#include "impedance_design/candidate_evaluation.h"
#include "impedance_design/design_loader.h"
#include "impedance_design/design_optimizer.h"
#include "json/json_document.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto document = hic::json::parse_json_text(hic::fuzz::as_text(data, size), "fuzz.json");
    const auto spec =
        hic::impedance_design::parse_design(document, "fuzz.json", HIC_FUZZ_DESIGN_DIR);
    const hic::impedance_design::CandidateEvaluator evaluator(spec);
    // Every free parameter at its low end, its high end and its centre.
    for (const double u : {0.0, 1.0, 0.5}) {
      std::vector<double> values;
      for (const auto& r : spec.free) values.push_back(hic::impedance_design::range_point(r, u));
      (void)evaluator.evaluate(values, true);
    }
  } catch (const hic::InputError&) {
  }
  return 0;
}
