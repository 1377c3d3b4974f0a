#include "engine/integrator_factory.h"

#include "engine/cvode_integrator.h"

namespace hic::sim {

using Method = scenario::SolverSpec::Method;

Method resolve_method(const scenario::SolverSpec& spec, const ControlledPlant&) {
  return spec.method == Method::Auto ? Method::Adams : spec.method;
}

std::unique_ptr<Integrator> make_integrator(ControlledPlant& plant,
                                            const scenario::SolverSpec& spec, double t0,
                                            const double* y0) {
  scenario::SolverSpec resolved = spec;
  resolved.method = resolve_method(spec, plant);
  switch (resolved.method) {
    case Method::Adams:
    case Method::Bdf:
      return std::make_unique<CvodeIntegrator>(plant, resolved, t0, y0);
    default:
      throw SolverError(std::string("the integration method '") +
                        scenario::kSolverMethodNames[static_cast<int>(resolved.method)] +
                        "' is not available in this build");
  }
}

}  // namespace hic::sim
