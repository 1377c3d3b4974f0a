#pragma once
// RAII wrapper of one CVODE integrator (SUNDIALS 6: SUNContext, N_Vector, CVODE memory,
// nonlinear and linear solvers). Every SUNDIALS return flag goes through one check that
// throws SolverError with the call's name.
#include <memory>
#include <stdexcept>
#include <string>

#include "scenario/scenario.h"
#include "sim/plant.h"
#include "sim/solver_stats.h"

namespace hic::sim {

class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CvodeIntegrator {
 public:
  // Adams-Moulton with fixed-point iteration (non-stiff; the default: the plants here are
  // mildly stiff at most at the chosen rates) or BDF with Newton and a dense direct solver.
  CvodeIntegrator(Plant& plant, const scenario::SolverSpec& spec, double t0, const double* y0);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Restart at a discontinuity (new held actuation, contact mode switch): CVODE must never
  // integrate across one. The first step is guessed from the last one.
  void restart(double t, const double* y);

  struct Reached {
    double t;
    bool at_root;  // stopped at a located root before t_stop
  };
  // Integrates from the current time to t_stop (exactly, with CVODE's stop time), or to the
  // first root of the plant's root functions.
  Reached advance(double t_stop);

  const double* state() const;
  double* state();
  double time() const { return t_; }
  // CVODE's root directions after advance() returned at_root.
  const int* root_directions() const;
  SolverStats stats() const;

 private:
  struct Handles;
  void accumulate_counters();
  void set_roots();

  Plant& plant_;
  std::unique_ptr<Handles> h_;
  double t_ = 0.0;
  double max_step_ = 0.0;
  int root_count_ = 0;
  SolverStats totals_;
};

}  // namespace hic::sim
