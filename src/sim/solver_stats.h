#pragma once
// CVODE statistics summed over all restarts of one run.
namespace hic::sim {

struct SolverStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  long restarts = 0;      // CVodeReInit calls: one per sample plus one per mode switch
  long root_returns = 0;  // times CVODE stopped at a located root
};

}  // namespace hic::sim
