#include "bics/diagnostics/shape.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace bics::diagnostics {

TaylorDeformation taylor_deformation(const surface::Surface& s) {
  const Eigen::Matrix3d S = s.second_moment();
  const double V = s.volume();
  Eigen::Matrix2d M;  // (x, z) block
  M << S(0, 0), S(0, 2), S(2, 0), S(2, 2);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(M);
  const double L = std::sqrt(5.0 * es.eigenvalues()[1] / V), B = std::sqrt(5.0 * es.eigenvalues()[0] / V);
  const Eigen::Vector2d v = es.eigenvectors().col(1);  // (x, z) of the long axis
  double angle = std::atan2(v[0], v[1]);
  if (angle > 0.5 * std::numbers::pi) angle -= std::numbers::pi;
  if (angle <= -0.5 * std::numbers::pi) angle += std::numbers::pi;
  return {(L - B) / (L + B), angle, L, B};
}

Eigen::Matrix3d stresslet(const surface::Surface& s, const sh::GridVector& f) {
  const Eigen::Vector3d c = s.centroid();
  Eigen::Matrix3d D;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) D(a, b) = s.integrate((s.position()[a].array() - c[a]) * f[b].array());
  Eigen::Matrix3d S = -0.5 * (D + D.transpose());
  S -= Eigen::Matrix3d::Identity() * (S.trace() / 3.0);
  return S;
}

}  // namespace bics::diagnostics
