#include "plants/joint_stops.h"

#include <algorithm>
#include <cmath>

namespace hic::sim {

JointStops::JointStops(const scenario::Limits2& limits, const model::ArmParameters& arm)
    : limit_{limits.low[0], limits.high[0], limits.low[1], limits.high[1]}, k_{1e4, 1e5} {
  // c = 2 sqrt(k m): the largest joint-1 inertia is I1 + m2 q2_max^2.
  const double reach = std::max(std::abs(limits.low[1]), std::abs(limits.high[1]));
  c_[0] = 2.0 * std::sqrt(k_[0] * (arm.I1 + arm.m2 * reach * reach));
  c_[1] = 2.0 * std::sqrt(k_[1] * arm.m2);
}

void JointStops::initialise(const Eigen::Vector2d& q) {
  for (int j = 0; j < 2; ++j) {
    engaged_[2 * j] = q[j] < limit_[2 * j];
    engaged_[2 * j + 1] = q[j] > limit_[2 * j + 1];
  }
}

// The stop's push on joint `side / 2`, positive while it pushes back into the range.
double JointStops::push(int side, const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const {
  const int j = side / 2;
  const double into = side % 2 == 0 ? limit_[side] - q[j] : q[j] - limit_[side];
  const double speed = side % 2 == 0 ? -qd[j] : qd[j];
  return k_[j] * into + c_[j] * speed;
}

void JointStops::roots(const Eigen::Vector2d& q, const Eigen::Vector2d& qd, double* g) const {
  for (int side = 0; side < 4; ++side) {
    const int j = side / 2;
    if (engaged_[side]) {
      g[side] = push(side, q, qd);
    } else {
      g[side] = side % 2 == 0 ? q[j] - limit_[side] : limit_[side] - q[j];
    }
  }
}

bool JointStops::on_roots(const int* directions) {
  bool changed = false;
  for (int side = 0; side < 4; ++side) {
    if (directions[side] >= 0) continue;  // only falling crossings end a state
    engaged_[side] = !engaged_[side];
    changed = true;
  }
  return changed;
}

Eigen::Vector2d JointStops::torque(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const {
  Eigen::Vector2d tau = Eigen::Vector2d::Zero();
  for (int side = 0; side < 4; ++side) {
    if (!engaged_[side]) continue;
    // Clamped at 0: the stop never pulls, also while CVODE locates its release.
    const double p = std::max(0.0, push(side, q, qd));
    tau[side / 2] += side % 2 == 0 ? p : -p;
  }
  return tau;
}

int JointStops::engaged_mask() const {
  int mask = 0;
  for (int side = 0; side < 4; ++side) mask |= engaged_[side] ? 1 << side : 0;
  return mask;
}

}  // namespace hic::sim
