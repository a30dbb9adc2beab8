#pragma once
// Direct sums over target-source pairs for kernels evaluated one pair at a time (internal).
#include <array>

#include "bics/kernels/kernel.hpp"

namespace bics::kernels {

/// u(x_t) += sum_s G(x_t, y_s) q_s with G(x, y) a 3x3 matrix.
template <class Tensor>
void add_stokeslet_sums(const Points& x, const Points& y, const Points& q, Points& u, Tensor&& G) {
  for (Eigen::Index t = 0; t < x.rows(); ++t) {
    const Eigen::Vector3d xt = x.row(t).transpose();
    for (Eigen::Index s = 0; s < y.rows(); ++s)
      u.row(t) += (G(xt, Eigen::Vector3d(y.row(s).transpose())) * q.row(s).transpose()).transpose();
  }
}

/// u_i(x_t) += sum_s T_ijk(y_s, x_t) m_j n_k with T(y, x) three 3x3 matrices (T[i](j, k)).
template <class Stress>
void add_stresslet_sums(const Points& x, const Points& y, const Points& n, const Points& m, Points& u, Stress&& T) {
  for (Eigen::Index t = 0; t < x.rows(); ++t) {
    const Eigen::Vector3d xt = x.row(t).transpose();
    for (Eigen::Index s = 0; s < y.rows(); ++s) {
      const std::array<Eigen::Matrix3d, 3> Ts = T(Eigen::Vector3d(y.row(s).transpose()), xt);
      for (int i = 0; i < 3; ++i) u(t, i) += m.row(s) * Ts[i] * n.row(s).transpose();
    }
  }
}

}  // namespace bics::kernels
