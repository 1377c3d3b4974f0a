#include "plants/joint_friction.h"

#include <algorithm>
#include <cmath>

namespace hic::plants {

JointFriction::JointFriction(const std::vector<double>& coulomb)
    : n_(static_cast<int>(coulomb.size())) {
  for (std::size_t j = 0; j < coulomb.size(); ++j) {
    if (coulomb[j] <= 0.0) continue;
    joint_.push_back(static_cast<int>(j));
    limit_.push_back(coulomb[j]);
  }
  state_.assign(joint_.size(), Stick);
  lambda_ = Eigen::VectorXd::Zero(root_count());
}

bool JointFriction::any_stuck() const {
  return std::find(state_.begin(), state_.end(), Stick) != state_.end();
}

bool JointFriction::stuck(int q_index) const {
  const auto at = std::find(joint_.begin(), joint_.end(), q_index);
  return at != joint_.end() && state_[static_cast<std::size_t>(at - joint_.begin())] == Stick;
}

void JointFriction::add_slip_torque(double* tau) const {
  for (std::size_t k = 0; k < joint_.size(); ++k) {
    if (state_[k] == SlipPositive) tau[joint_[k]] -= limit_[k];
    if (state_[k] == SlipNegative) tau[joint_[k]] += limit_[k];
  }
}

// D_FF qdd_F = r0_F + tau_f,F, qdd_S = 0, lambda_S = D_SF qdd_F - r0_S.
void JointFriction::solve(const Eigen::MatrixXd& D, const Eigen::VectorXd& r0) const {
  rhs_ = r0;
  add_slip_torque(rhs_.data());
  free_.clear();
  for (int j = 0; j < n_; ++j) {
    if (!stuck(j)) free_.push_back(j);
  }
  qdd_.setZero(n_);
  xf_.resize(static_cast<Eigen::Index>(free_.size()));
  if (!free_.empty()) {
    dff_ = D(free_, free_);
    llt_.compute(dff_);
    xf_ = llt_.solve(rhs_(free_));
    qdd_(free_) = xf_;
  }
  for (std::size_t k = 0; k < joint_.size(); ++k) {
    const int j = joint_[k];
    lambda_(static_cast<Eigen::Index>(k)) =
        state_[k] != Stick ? 0.0
                           : (free_.empty() ? 0.0 : D.row(j)(free_).dot(xf_)) - rhs_(j);
  }
}

void JointFriction::settle(const double* qd, const Eigen::MatrixXd& D, const Eigen::VectorXd& r0,
                           const std::vector<char>& at_root) {
  const int rounds = 2 * root_count() + 2;  // each round changes one joint; bounded
  for (int round = 0; round < rounds; ++round) {
    solve(D, r0);
    int worst = -1;
    double worst_ratio = 0.0;
    for (std::size_t k = 0; k < joint_.size(); ++k) {
      if (state_[k] != Stick) continue;
      const double ratio = std::abs(lambda_(static_cast<Eigen::Index>(k))) / limit_[k];
      const bool over = at_root[k] ? ratio >= 1.0 : ratio > 1.0;
      if (over && ratio > worst_ratio) {
        worst = static_cast<int>(k);
        worst_ratio = ratio;
      }
    }
    if (worst >= 0) {  // slips against the torque that would hold it
      const auto w = static_cast<std::size_t>(worst);
      state_[w] = lambda_(worst) > 0.0 ? SlipNegative : SlipPositive;
      continue;
    }
    int back = -1;  // at rest, and its slip friction would drive it backwards: it holds
    for (std::size_t k = 0; k < joint_.size() && back < 0; ++k) {
      if (state_[k] == Stick || qd[joint_[k]] != 0.0) continue;
      const double direction = state_[k] == SlipPositive ? 1.0 : -1.0;
      if (direction * qdd_(joint_[k]) < 0.0) back = static_cast<int>(k);
    }
    if (back < 0) break;
    state_[static_cast<std::size_t>(back)] = Stick;
  }
}

bool JointFriction::record(const std::vector<State>& before) {
  changed_.clear();
  for (std::size_t k = 0; k < joint_.size(); ++k) {
    if (state_[k] != before[k]) changed_.push_back(static_cast<int>(k));
  }
  return !changed_.empty();
}

void JointFriction::initialise(const double* qd, const Eigen::MatrixXd& D,
                               const Eigen::VectorXd& r0) {
  for (std::size_t k = 0; k < joint_.size(); ++k) {
    const double v = qd[joint_[k]];
    state_[k] = v > 0.0 ? SlipPositive : v < 0.0 ? SlipNegative : Stick;
  }
  if (any_stuck()) settle(qd, D, r0, std::vector<char>(joint_.size(), 0));
  changed_.clear();
}

void JointFriction::accelerations(const Eigen::MatrixXd& D, const Eigen::VectorXd& r0,
                                  double* qdd) const {
  solve(D, r0);
  std::copy(qdd_.data(), qdd_.data() + n_, qdd);
}

void JointFriction::roots(const double* qd, const Eigen::MatrixXd& D, const Eigen::VectorXd& r0,
                          double* g) const {
  if (any_stuck()) solve(D, r0);
  for (std::size_t k = 0; k < joint_.size(); ++k) {
    const double v = qd[joint_[k]];
    switch (state_[k]) {
      case Stick:
        g[k] = limit_[k] - std::abs(lambda_(static_cast<Eigen::Index>(k)));
        break;
      case SlipPositive:
        g[k] = v;
        break;
      case SlipNegative:
        g[k] = -v;
        break;
    }
  }
}

bool JointFriction::on_roots(double* qd, const int* directions, const Eigen::MatrixXd& D,
                             const Eigen::VectorXd& r0) {
  const std::vector<State> before = state_;
  std::vector<char> at_root(joint_.size(), 0);
  bool fired = false;
  for (std::size_t k = 0; k < joint_.size(); ++k) {
    if (directions[k] >= 0) continue;  // only falling crossings end a state
    at_root[k] = 1;
    fired = true;
    if (state_[k] == Stick) continue;  // settle releases it
    qd[joint_[k]] = 0.0;  // at rest (located to the integrator's tolerance)
    state_[k] = Stick;
  }
  settle(qd, D, r0, at_root);
  // a joint that came to rest and slipped on in the same direction has nothing to report,
  // but its qd was set: the integrator restarts all the same
  return record(before) || fired;
}

bool JointFriction::resolve(const double* qd, const Eigen::MatrixXd& D, const Eigen::VectorXd& r0) {
  const std::vector<State> before = state_;
  settle(qd, D, r0, std::vector<char>(joint_.size(), 0));
  if (started_) return record(before);
  started_ = true;  // the start under the first actuation: every joint's state is news
  changed_.clear();
  for (std::size_t k = 0; k < joint_.size(); ++k) changed_.push_back(static_cast<int>(k));
  return true;
}

std::vector<FrictionEvent> JointFriction::last_events(
    const std::vector<std::string>& joint_names) const {
  static const char* const names[] = {"stick", "slip_positive", "slip_negative"};  // State's order
  std::vector<FrictionEvent> out;
  for (const int k : changed_) {
    const auto j = static_cast<std::size_t>(joint_[static_cast<std::size_t>(k)]);
    out.push_back({j < joint_names.size() ? joint_names[j] : "q" + std::to_string(j + 1),
                   names[static_cast<int>(state_[static_cast<std::size_t>(k)])]});
  }
  return out;
}

}  // namespace hic::plants
