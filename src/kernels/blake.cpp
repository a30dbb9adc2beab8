#include "bics/kernels/blake.hpp"

#include <cmath>
#include <sstream>

#include "bics/util/error.hpp"
#include "bics/util/log.hpp"

namespace bics::kernels {

namespace {
Eigen::Matrix3d stokeslet_tensor(const Eigen::Vector3d& r) {
  const double d = r.norm();
  return Eigen::Matrix3d::Identity() / d + r * r.transpose() / (d * d * d);
}
}  // namespace

Eigen::Matrix3d blake_tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double wall_x, int side, bool regular) {
  // local coordinates: (tangential y, tangential z, normal height), normal axis last
  auto local = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v[1], v[2], side * (v[0] - wall_x)); };
  const Eigen::Vector3d xl = local(x), yl = local(y);
  const double h = yl[2];
  const Eigen::Vector3d ys(yl[0], yl[1], -h);
  const Eigen::Vector3d r = xl - yl, R = xl - ys;
  const double Rn = R.norm(), R3 = R[2];
  const double iR = 1.0 / Rn, iR3 = iR * iR * iR, iR5 = iR3 * iR * iR;
  Eigen::Matrix3d G = -stokeslet_tensor(R);
  if (!regular) G += stokeslet_tensor(r);
  const double M[3] = {1.0, 1.0, -1.0};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      const double dik = i == k ? 1.0 : 0.0, di3 = i == 2 ? 1.0 : 0.0, d3k = k == 2 ? 1.0 : 0.0;
      const double dA = h * (dik * iR3 - 3.0 * R[i] * R[k] * iR5) + di3 * R[k] * iR3 - (dik * R3 + R[i] * d3k) * iR3 +
                        3.0 * R[i] * R3 * R[k] * iR5;
      G(i, k) += 2.0 * h * M[k] * dA;  // M_jk is diagonal: j = k
    }
  // back to global axes (x normal): permutation and the reflection of the normal component
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();  // global = P local
  P(0, 2) = side;
  P(1, 0) = 1.0;
  P(2, 1) = 1.0;
  return P * G * P.transpose();
}

BlakeKernel::BlakeKernel(double wall_x, int side) : xw_(wall_x), side_(side) {
  require(side == 1 || side == -1, "one-wall kernel: the fluid side must be +1 (x > wall) or -1 (x < wall)");
}

std::string BlakeKernel::name() const {
  std::ostringstream s;
  s << "one wall at x = " << xw_ << " (fluid at x " << (side_ > 0 ? ">" : "<") << " " << xw_ << ")";
  return s.str();
}

void BlakeKernel::stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event("KernelOneWall"));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s)
      u.row(t) += (blake_tensor(x.row(t).transpose(), y.row(s).transpose(), xw_, side_, false) * q.row(s).transpose()).transpose();
}

void BlakeKernel::regular_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event("KernelOneWall"));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s)
      u.row(t) += (blake_tensor(x.row(t).transpose(), y.row(s).transpose(), xw_, side_, true) * q.row(s).transpose()).transpose();
}

void BlakeKernel::stresslet(const Points&, const Points&, const Points&, const Points&, Points&) const {
  throw Error("the stress tensor of the one-wall kernel is not implemented yet: with one wall, use lambda = 1 "
              "deformable cells (viscosity contrast and rigid particles need the double layer)");
}

void BlakeKernel::regular_stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const {
  stresslet(x, y, n, m, u);
}

}  // namespace bics::kernels
