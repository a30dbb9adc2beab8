#include <cmath>
#include <sstream>

#include "bics/kernels/blake.hpp"
#include "bics/kernels/two_wall.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"
#include "pair_sums.hpp"

namespace bics::kernels {

TwoWallKernel::TwoWallKernel(double gap, const TwoWallTable::Options& opt)
    : W_(gap), table_(std::make_unique<TwoWallTable>(gap, opt)) {}

TwoWallKernel::TwoWallKernel(double gap) : W_(gap), exact_(std::make_unique<TwoWallExact>(gap)) {}

std::string TwoWallKernel::name() const {
  std::ostringstream s;
  s << "two walls at x = -" << 0.5 * W_ << ", +" << 0.5 * W_ << " (Liron-Mochon, ";
  if (exact_)
    s << "exact quadrature)";
  else
    s << "tabulated, tolerance " << table_->tol() << ")";
  return s.str();
}

namespace {
void require_in_gap(double xt, double xs, double W) {
  if (std::abs(xt) > 0.5 * W || std::abs(xs) >= 0.5 * W)
    throw Error("two-wall kernel: a point lies outside the gap |x| < W/2 = " + std::to_string(0.5 * W) +
                " (x = " + std::to_string(std::abs(xt) > 0.5 * W ? xt : xs) +
                "); keep every cell between the walls. After steps of a run this means that a cell crossed a wall: "
                "the run went unstable (lower dt or use the adaptive integrator) or a cell was pushed into a wall");
}
}  // namespace

WallScalars TwoWallKernel::scalars(double rho, double xt, double xs, bool derivatives) const {
  require_in_gap(xt, xs, W_);
  return exact_ ? exact_->correction(rho, xt, xs) : table_->correction(rho, xt, xs, derivatives);
}

WallScalars TwoWallKernel::smooth_scalars(double rho, double xt, double xs, bool derivatives) const {
  require_in_gap(xt, xs, W_);
  return table_ ? table_->smooth(rho, xt, xs, derivatives) : exact_->remainder(rho, xt, xs);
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

std::array<Eigen::Matrix3d, 3> TwoWallKernel::stress(const Eigen::Vector3d& y, const Eigen::Vector3d& x,
                                                     bool regular) const {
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
  add_stokeslet_sums(x, y, q, u,
                     [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return tensor(a, b, false); });
}
void TwoWallKernel::regular_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event(event_name(bool(exact_))));
  add_stokeslet_sums(x, y, q, u,
                     [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return tensor(a, b, true); });
}
void TwoWallKernel::stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const {
  log::Scope scope(log::event(event_name(bool(exact_))));
  add_stresslet_sums(x, y, n, m, u,
                     [&](const Eigen::Vector3d& ys, const Eigen::Vector3d& xt) { return stress(ys, xt, false); });
}
void TwoWallKernel::regular_stresslet(const Points& x, const Points& y, const Points& n, const Points& m,
                                      Points& u) const {
  log::Scope scope(log::event(event_name(bool(exact_))));
  add_stresslet_sums(x, y, n, m, u,
                     [&](const Eigen::Vector3d& ys, const Eigen::Vector3d& xt) { return stress(ys, xt, true); });
}

void TwoWallKernel::image_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event("KernelTwoWallImages"));
  // both walls' Blake images, in Cartesian form applied to the loads directly
  const double wall_x[2] = {-0.5 * W_, 0.5 * W_};
  const int side[2] = {1, -1};
  add_blake_image_stokeslets(x, y, q, u, wall_x, side, 2);
}
void TwoWallKernel::image_stresslet(const Points& x, const Points& y, const Points& n, const Points& m,
                                    Points& u) const {
  log::Scope scope(log::event("KernelTwoWallImages"));
  add_stresslet_sums(x, y, n, m, u, [&](const Eigen::Vector3d& ys, const Eigen::Vector3d& xt) {
    auto A = blake_stress(ys, xt, -0.5 * W_, 1, true);
    const auto B = blake_stress(ys, xt, 0.5 * W_, -1, true);
    for (int i = 0; i < 3; ++i) A[i] += B[i];
    return A;
  });
}
Eigen::Matrix3d TwoWallKernel::smooth_tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y) const {
  const Eigen::Vector2d rho(x[1] - y[1], x[2] - y[2]);
  return assemble_tensor(smooth_scalars(rho.norm(), x[0], y[0], false), rho);
}

void TwoWallKernel::smooth_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event(event_name(bool(exact_))));
  add_stokeslet_sums(x, y, q, u,
                     [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return smooth_tensor(a, b); });
}
std::array<Eigen::Matrix3d, 3> TwoWallKernel::smooth_stress(const Eigen::Vector3d& y, const Eigen::Vector3d& x) const {
  const Eigen::Vector2d rho(y[1] - x[1], y[2] - x[2]);
  return assemble_stress(smooth_scalars(rho.norm(), y[0], x[0], true), rho);
}

void TwoWallKernel::smooth_stresslet(const Points& x, const Points& y, const Points& n, const Points& m,
                                     Points& u) const {
  log::Scope scope(log::event(event_name(bool(exact_))));
  // stress at the source y of a force at the target x
  add_stresslet_sums(x, y, n, m, u,
                     [&](const Eigen::Vector3d& ys, const Eigen::Vector3d& xt) { return smooth_stress(ys, xt); });
}

}  // namespace bics::kernels
