#include <cmath>
#include <sstream>

#include "bics/kernels/blake.hpp"
#include "bics/kernels/two_wall.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"

namespace bics::kernels {

TwoWallKernel::TwoWallKernel(double gap, const TwoWallTable::Options& opt)
    : W_(gap), table_(std::make_unique<TwoWallTable>(gap, opt)) {}

TwoWallKernel::TwoWallKernel(double gap) : W_(gap), exact_(std::make_unique<TwoWallExact>(gap)) {}

std::string TwoWallKernel::name() const {
  std::ostringstream s;
  s << "two walls at x = -" << 0.5 * W_ << ", +" << 0.5 * W_ << " (Liron-Mochon, ";
  if (exact_) s << "exact quadrature)";
  else s << "tabulated, tolerance " << table_->tol() << ")";
  return s.str();
}

WallScalars TwoWallKernel::scalars(double rho, double xt, double xs, bool derivatives) const {
  if (std::abs(xt) > 0.5 * W_ || std::abs(xs) >= 0.5 * W_)
    throw Error("two-wall kernel: a point lies outside the gap |x| < W/2 = " + std::to_string(0.5 * W_) +
                "; keep every cell between the walls");
  return exact_ ? exact_->correction(rho, xt, xs) : table_->correction(rho, xt, xs, derivatives);
}

WallScalars TwoWallKernel::smooth_scalars(double rho, double xt, double xs, bool derivatives) const {
  if (std::abs(xt) > 0.5 * W_ || std::abs(xs) >= 0.5 * W_)
    throw Error("two-wall kernel: a point lies outside the gap |x| < W/2 = " + std::to_string(0.5 * W_) +
                "; keep every cell between the walls");
  if (table_) return table_->smooth(rho, xt, xs, derivatives);
  WallScalars s = exact_->correction(rho, xt, xs);
  s -= blake_image_scalars(rho, xt, xs, -0.5 * W_, 1, derivatives);
  s -= blake_image_scalars(rho, xt, xs, 0.5 * W_, -1, derivatives);
  return s;
}

Eigen::Matrix3d TwoWallKernel::tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y, bool regular) const {
  const Eigen::Vector2d rho(x[1] - y[1], x[2] - y[2]);
  Eigen::Matrix3d G = assemble_tensor(scalars(rho.norm(), x[0], y[0], false), rho);
  if (!regular) {
    const Eigen::Vector3d r = x - y;
    const double d = r.norm();
    G += Eigen::Matrix3d::Identity() / d + r * r.transpose() / (d * d * d);
  }
  return G;
}

std::array<Eigen::Matrix3d, 3> TwoWallKernel::stress(const Eigen::Vector3d& y, const Eigen::Vector3d& x, bool regular) const {
  const Eigen::Vector2d rho(y[1] - x[1], y[2] - x[2]);
  std::array<Eigen::Matrix3d, 3> T = assemble_stress(scalars(rho.norm(), y[0], x[0], true), rho);
  if (!regular) {
    const Eigen::Vector3d r = y - x;
    const double d = r.norm(), c = -6.0 / std::pow(d, 5);
    for (int i = 0; i < 3; ++i) T[i] += c * r[i] * r * r.transpose();
  }
  return T;
}

namespace {
const char* event_name(bool exact) { return exact ? "KernelTwoWallExact" : "KernelTwoWall"; }
}  // namespace

void TwoWallKernel::stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event(event_name(bool(exact_))));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s)
      u.row(t) += (tensor(x.row(t).transpose(), y.row(s).transpose(), false) * q.row(s).transpose()).transpose();
}
void TwoWallKernel::regular_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event(event_name(bool(exact_))));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s)
      u.row(t) += (tensor(x.row(t).transpose(), y.row(s).transpose(), true) * q.row(s).transpose()).transpose();
}
void TwoWallKernel::stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const {
  log::Scope scope(log::event(event_name(bool(exact_))));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s) {
      const auto T = stress(y.row(s).transpose(), x.row(t).transpose(), false);
      for (int i = 0; i < 3; ++i) u(t, i) += m.row(s) * T[i] * n.row(s).transpose();
    }
}
void TwoWallKernel::regular_stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const {
  log::Scope scope(log::event(event_name(bool(exact_))));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s) {
      const auto T = stress(y.row(s).transpose(), x.row(t).transpose(), true);
      for (int i = 0; i < 3; ++i) u(t, i) += m.row(s) * T[i] * n.row(s).transpose();
    }
}

void TwoWallKernel::image_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event("KernelTwoWallImages"));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s) {
      const Eigen::Vector3d xt = x.row(t).transpose(), ys = y.row(s).transpose();
      u.row(t) += ((blake_tensor(xt, ys, -0.5 * W_, 1, true) + blake_tensor(xt, ys, 0.5 * W_, -1, true)) * q.row(s).transpose())
                      .transpose();
    }
}
void TwoWallKernel::image_stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const {
  log::Scope scope(log::event("KernelTwoWallImages"));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s) {
      const Eigen::Vector3d xt = x.row(t).transpose(), ys = y.row(s).transpose();
      const auto A = blake_stress(ys, xt, -0.5 * W_, 1, true), B = blake_stress(ys, xt, 0.5 * W_, -1, true);
      for (int i = 0; i < 3; ++i) u(t, i) += m.row(s) * (A[i] + B[i]) * n.row(s).transpose();
    }
}
void TwoWallKernel::smooth_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event(event_name(bool(exact_))));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s) {
      const Eigen::Vector2d rho(x(t, 1) - y(s, 1), x(t, 2) - y(s, 2));
      u.row(t) += (assemble_tensor(smooth_scalars(rho.norm(), x(t, 0), y(s, 0), false), rho) * q.row(s).transpose()).transpose();
    }
}
void TwoWallKernel::smooth_stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const {
  log::Scope scope(log::event(event_name(bool(exact_))));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s) {
      // stress at the source y of a force at the target x
      const Eigen::Vector2d rho(y(s, 1) - x(t, 1), y(s, 2) - x(t, 2));
      const auto T = assemble_stress(smooth_scalars(rho.norm(), y(s, 0), x(t, 0), true), rho);
      for (int i = 0; i < 3; ++i) u(t, i) += m.row(s) * T[i] * n.row(s).transpose();
    }
}

}  // namespace bics::kernels
