#pragma once
// A serial chain read from URDF (docs/serial-chain.md) carrying the passive tool of the arm
// plant on a spring-damper, in a task space of m = 2 or 3 of the tool point's coordinates,
// optionally against the planar surface with a hole (m = 2), a half-space table or a set of
// solids (m = 3, model/contact_geometry/).
// State: q (n), qd (n), then the tool p (m) and pd (m).
//   D(q) qdd + C(q, qd) qd + g(q) + B qd = u - J^T F + tau_stops + tau_f   chain (KDL), F = wrist
//   force on the tool, tau_f the joints' Coulomb friction (plants/joint_friction.h)
//   m_t pdd = F + F_contact(p, pd) + m_t S gravity        tool
//   F = K_t (x - p) + B_t (v - pd)                        the wrist sensor reads the spring
// The inner loop (eq. 3) in operational-space form with the controller's model of the chain
// (model/operational_space.h), with the null-space posture term for redundant chains and a
// damped pseudo-inverse near singularities (counted in the run's warnings).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/contact_geometry/point_contact.h"
#include "model/contact_mode.h"
#include "model/operational_space.h"
#include "model/serial_chain.h"
#include "model/surface_with_hole.h"
#include "plants/controlled_plant.h"
#include "plants/joint_friction.h"
#include "plants/joint_stops.h"
#include "plants/plant_model.h"
#include "scenario/scenario.h"

namespace hic::plants {

class SerialChainPlant final : public ControlledPlant {
 public:
  // From the compiled plant (plants/plant_model.h): its URDF parse and its initial joint
  // position (else solved here by inverse kinematics).
  SerialChainPlant(const scenario::Scenario& scenario, const plants::PlantModel& model);
  explicit SerialChainPlant(const scenario::Scenario& scenario);  // reads the URDF if needed
  // For compile_plant: q(0) by inverse kinematics of x(0) from the posture, and the diagonal
  // of the task inertia Lambda(q0), into `model` (whose urdf is set). Throws InputError when
  // x(0) is out of reach.
  static void solve_initial(const scenario::Scenario& scenario, plants::PlantModel& model);
  ~SerialChainPlant() override;

  int state_size() const override { return 2 * n_ + 2 * m_; }
  bool derivative(double t, const double* y, double* ydot) const override;
  int root_count() const override;
  void roots(double t, const double* y, double* g) const override;
  bool on_roots(double t, double* y, const int* directions) override;
  bool on_actuation(double t, const double* y) override;

  int axes() const override { return m_; }
  void initial_state(double* y) const override;
  void measure(double t, const double* y, Sensors& out) const override;
  void actuate(double t, const double* y, const double* a, const Sensors& measured) override;
  std::vector<std::string> extra_columns() const override;
  void extra_values(double t, const double* y, double* out) const override;
  void extra_symbols(const double* y, double* q) const override;
  std::string mode_name() const override;
  std::vector<StopEvent> stop_events() const override;
  std::vector<FrictionEvent> friction_events() const override;
  std::vector<std::pair<std::string, double>> final_values(const double* y) const override;
  std::vector<std::string> warnings() const override;

 private:
  struct Work;  // per-call scratch, sized once
  using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;  // m <= 3, no heap
  void hold(const Eigen::VectorXd& u);
  void check_in_ranges(const Eigen::VectorXd& q) const;  // throws InputError at /initial/q
  void task_state(const double* y, Eigen::VectorXd& x, Eigen::VectorXd& v) const;
  TaskVector spring_force(const double* y) const;  // F, N
  model::TipLoad tip_load(const double* y) const;       // surface tasks only
  double table_force(const double* y) const;            // N, normal push of the table
  TaskVector table_contact(const double* y) const;
  // N on the tool from the surface, the table or the solids, per task axis (zero when free).
  TaskVector contact_force(const double* y) const;
  model::PointLoad point_load(const double* y) const;  // contacts (solids) only
  // work_->tau = u + tau_stops at y; returns the wrist force's reaction on the arm (base frame)
  Eigen::Vector3d applied_load(const double* y, const TaskVector& F) const;
  // work_->D = D(q) and work_->r0 = D qdd0, the joint forces but friction, at y (joint_friction.h)
  void friction_load(const double* y) const;

  std::string file_;  // the scenario's, for errors
  int n_ = 0, m_ = 0;
  std::unique_ptr<model::SerialChain> chain_;
  std::unique_ptr<model::SerialChain> controller_;  // the inner loop's model; null: chain_'s
  const model::SerialChain& controller_model() const { return controller_ ? *controller_ : *chain_; }
  model::TaskSpace task_;
  model::PostureSpec posture_;
  model::SingularityGuard guard_;
  scenario::ToolSpec tool_;
  Eigen::VectorXd gravity_task_;  // S gravity, m/s^2
  TaskVector sensor_tare_;        // N added to the wrist reading: m_t S g when tared, else 0
  std::optional<model::SurfaceParameters> surface_;
  std::optional<scenario::TableSpec> table_;
  model::ContactMode mode_;
  bool on_table_ = false;
  std::vector<model::ContactSolid> solids_;  // "contacts": 3-D solids (docs/contact-3d.md)
  model::PointContactMode point_mode_;
  std::vector<double> torque_limit_;  // per joint, 0: none
  std::vector<model::ChainJoint> joints_;
  Eigen::VectorXd x0_, v0_;
  std::optional<Eigen::VectorXd> q0_;  // initial.q when given (x0_ is then its kinematics)
  Eigen::VectorXd solved_q0_;          // the compiled q(0) of x(0); empty: solve it
  model::JointRanges ranges_;          // where the stops let the joints be (IK stays inside)
  Eigen::VectorXd u_;  // held joint actuation
  std::unique_ptr<Work> work_;
  long saturated_samples_ = 0;
  bool saturated_now_ = false;
  long damped_samples_ = 0;
  double largest_damping_ = 0.0;
  double smallest_manipulability_ = 1e300;
  // Per joint: samples with |qd| above the URDF's <limit velocity> (0: none given), the largest
  std::vector<long> fast_samples_;
  std::vector<double> fastest_;
  std::optional<JointStops> stops_;  // URDF limits as stops (plants/chain_joint_stops.h)
  long stop_samples_ = 0;            // samples with a joint on a stop
  std::optional<JointFriction> friction_;  // the URDF's <dynamics friction>; none: no joint has it
  int surface_roots() const { return surface_ ? model::root_count(mode_) : 0; }
  int solid_roots() const { return solids_.empty() ? 0 : model::root_count(solids_, point_mode_); }
  // The stops' roots after the contact roots, then the joint friction's.
  int friction_roots_at() const { return root_count() - (friction_ ? friction_->root_count() : 0); }
  int stop_roots_at() const { return friction_roots_at() - (stops_ ? stops_->root_count() : 0); }
};

}  // namespace hic::plants
