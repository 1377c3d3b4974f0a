#pragma once
// Coulomb friction in the joints of a serial chain, from the URDF's <dynamics friction>
// (docs/serial-chain.md, "Joint friction"). Joint j with f_j > 0 is in one of three states:
//   slip_positive (qd_j > 0):  tau_f,j = -f_j      root  g = qd_j    falls through 0: it stops
//   slip_negative (qd_j < 0):  tau_f,j = +f_j      root  g = -qd_j
//   stick (qd_j = 0):          tau_f,j = lambda_j, whatever holds qdd_j = 0, while
//                              |lambda_j| <= f_j   root  g = f_j - |lambda_j|
// The stuck joints are constraints, not springs: with S the stuck set and F the others, the
// chain's D qdd = r0 + tau_f (r0 = tau - C qd - g - B qd + J^T f, everything but the friction)
// with qdd_S = 0 gives
//   D_FF qdd_F = r0_F + tau_f,F        lambda_S = D_SF qdd_F - r0_S.
// Which joints stick is an active set (resolve): release the stuck joint whose |lambda| / f is
// largest above 1 (it slips against lambda), solve again; hold again a joint at rest that its
// slip friction alone would drive backwards; until neither happens.
// The state changes at located events (a slipping joint's qd crosses 0: it sticks, or slips
// back when its lambda is over the limit; a stuck joint's |lambda| reaches f_j: it slips), at
// any other event of the plant, and at a sample, where the held actuation jumps.
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace hic::plants {

// A joint whose friction state changed at an event, for the run summary: the joint's name and
// the state entered ("stick", "slip_positive", "slip_negative").
struct FrictionEvent {
  std::string joint;
  std::string state;
};

class JointFriction {
 public:
  // coulomb: f_j >= 0 per joint of q (N m or N); joints with 0 have no friction.
  explicit JointFriction(const std::vector<double>& coulomb);

  bool any() const { return !joint_.empty(); }  // some joint has friction
  int root_count() const { return static_cast<int>(joint_.size()); }
  bool any_stuck() const;
  bool stuck(int q_index) const;

  // The states at the initial state: slipping where qd != 0, else as resolve decides.
  void initialise(const double* qd, const Eigen::MatrixXd& D, const Eigen::VectorXd& r0);
  // tau[j] += the kinetic friction of every slipping joint j (the stuck ones' is lambda).
  void add_slip_torque(double* tau) const;
  // qdd (n) of D qdd = r0 + tau_f with qdd_S = 0 on the stuck joints.
  void accelerations(const Eigen::MatrixXd& D, const Eigen::VectorXd& r0, double* qdd) const;
  // One root per joint with friction, in q order. D and r0 are read only while some joint sticks.
  void roots(const double* qd, const Eigen::MatrixXd& D, const Eigen::VectorXd& r0,
             double* g) const;
  // At a located root: the joints whose qd crossed 0 are put at rest (qd_j = 0) and held,
  // then resolve. True when a state changed (the integrator restarts).
  bool on_roots(double* qd, const int* directions, const Eigen::MatrixXd& D,
                const Eigen::VectorXd& r0);
  // The load changed (another event, a new actuation): release or hold again. True on a change,
  // and at its first call, which reports every joint's state (the start under the first torque).
  bool resolve(const double* qd, const Eigen::MatrixXd& D, const Eigen::VectorXd& r0);
  // The joints whose state the last on_roots, resolve or initialise changed, named by q index.
  std::vector<FrictionEvent> last_events(const std::vector<std::string>& joint_names) const;

 private:
  enum State : char { Stick, SlipPositive, SlipNegative };
  // lambda (per friction joint, 0 unless stuck) and qdd for the current states
  void solve(const Eigen::MatrixXd& D, const Eigen::VectorXd& r0) const;
  // The active set from the current states; at_root (per friction joint): its root fired,
  // and |lambda| = f already releases it. Records the joints that changed.
  void settle(const double* qd, const Eigen::MatrixXd& D, const Eigen::VectorXd& r0,
              const std::vector<char>& at_root);
  bool record(const std::vector<State>& before);  // changed_ from `before`; true if any

  std::vector<int> joint_;     // q index of each joint with friction
  std::vector<double> limit_;  // its f_j
  std::vector<State> state_;
  std::vector<int> changed_;   // friction joints whose state the last update changed
  bool started_ = false;       // resolve has run once
  int n_ = 0;
  // work of solve, sized once
  mutable Eigen::VectorXd rhs_, qdd_, lambda_, xf_;
  mutable Eigen::MatrixXd dff_;
  mutable Eigen::LLT<Eigen::MatrixXd> llt_;
  mutable std::vector<int> free_, held_;
};

}  // namespace hic::plants
