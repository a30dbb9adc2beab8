#include <cmath>

#include "bics/kernels/kernel.hpp"
#include "bics/util/log.hpp"
#include "bics/util/simd.hpp"

namespace bics::kernels {

BICS_PAIR_KERNEL Eigen::Vector3d stokeslet_sum(const Eigen::Vector3d& x, const Points& y, const Points& q) {
  double u0 = 0, u1 = 0, u2 = 0;
  const Eigen::Index n = y.rows();
#pragma omp simd reduction(+ : u0, u1, u2)
  for (Eigen::Index s = 0; s < n; ++s) {
    const double r0 = x[0] - y(s, 0), r1 = x[1] - y(s, 1), r2 = x[2] - y(s, 2);
    const double r2s = r0 * r0 + r1 * r1 + r2 * r2;
    const double ir = 1.0 / std::sqrt(r2s), ir3 = ir * ir * ir;
    const double rq = (r0 * q(s, 0) + r1 * q(s, 1) + r2 * q(s, 2)) * ir3;
    u0 += q(s, 0) * ir + r0 * rq;
    u1 += q(s, 1) * ir + r1 * rq;
    u2 += q(s, 2) * ir + r2 * rq;
  }
  return {u0, u1, u2};
}

BICS_PAIR_KERNEL Eigen::Vector3d stresslet_sum(const Eigen::Vector3d& x, const Points& y, const Points& n,
                                               const Points& m) {
  double u0 = 0, u1 = 0, u2 = 0;
  const Eigen::Index ns = y.rows();
#pragma omp simd reduction(+ : u0, u1, u2)
  for (Eigen::Index s = 0; s < ns; ++s) {
    // rhat = y - x
    const double r0 = y(s, 0) - x[0], r1 = y(s, 1) - x[1], r2 = y(s, 2) - x[2];
    const double r2s = r0 * r0 + r1 * r1 + r2 * r2;
    const double ir2 = 1.0 / r2s, ir5 = ir2 * ir2 / std::sqrt(r2s);
    const double c =
        -6.0 * (r0 * m(s, 0) + r1 * m(s, 1) + r2 * m(s, 2)) * (r0 * n(s, 0) + r1 * n(s, 1) + r2 * n(s, 2)) * ir5;
    u0 += c * r0;
    u1 += c * r1;
    u2 += c * r2;
  }
  return {u0, u1, u2};
}

void FreeSpaceKernel::stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event("KernelFreeSpace"));
  for (Eigen::Index t = 0; t < x.rows(); ++t) u.row(t) += stokeslet_sum(x.row(t).transpose(), y, q).transpose();
}

void FreeSpaceKernel::stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const {
  log::Scope scope(log::event("KernelFreeSpace"));
  for (Eigen::Index t = 0; t < x.rows(); ++t) u.row(t) += stresslet_sum(x.row(t).transpose(), y, n, m).transpose();
}

}  // namespace bics::kernels
