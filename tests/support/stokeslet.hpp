#pragma once
// The free-space Stokeslet S = I/r + rr/r^3 as a tensor, for kernel tests.
#include <Eigen/Core>

namespace bics::test {

inline Eigen::Matrix3d stokeslet(const Eigen::Vector3d& r) {
  const double d = r.norm();
  return Eigen::Matrix3d::Identity() / d + r * r.transpose() / (d * d * d);
}

}  // namespace bics::test
