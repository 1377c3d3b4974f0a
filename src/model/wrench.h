#pragma once
// A wrench: a force and a moment about a stated point, both in the base frame.
#include <Eigen/Core>

namespace hic::model {

struct Wrench {
  Eigen::Vector3d force{0.0, 0.0, 0.0};   // N
  Eigen::Vector3d moment{0.0, 0.0, 0.0};  // N m, about the point its user names
};

}  // namespace hic::model
