#include "bics/surface/closest_point.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "bics/sh/rotation.hpp"
#include "bics/sh/transform.hpp"

namespace bics::surface {

namespace {
constexpr double pi = std::numbers::pi;

Eigen::Matrix3d quarter_turn() { return sh::pole_to(0.5 * pi, 0.0); }  // Ry(pi/2)

// Newton on f(a) = |x(a) - t|^2/2 in the regular part of the parametrization.
bool newton(const sh::ShVector& x, const Eigen::Vector3d& t, double& th, double& ph) {
  for (int it = 0; it < 30; ++it) {
    const sh::PointDerivatives d = sh::evaluate_derivatives(x, th, ph);
    const Eigen::Vector3d r = d.x - t;
    const Eigen::Vector2d g(d.x_t.dot(r), d.x_p.dot(r));
    Eigen::Matrix2d H;
    H << d.x_t.dot(d.x_t) + d.x_tt.dot(r), d.x_t.dot(d.x_p) + d.x_tp.dot(r), d.x_t.dot(d.x_p) + d.x_tp.dot(r),
        d.x_p.dot(d.x_p) + d.x_pp.dot(r);
    Eigen::Matrix2d Gn;  // Gauss-Newton fallback when the Hessian is not positive definite
    Gn << d.x_t.dot(d.x_t), d.x_t.dot(d.x_p), d.x_t.dot(d.x_p), d.x_p.dot(d.x_p);
    Eigen::Vector2d step = (H.determinant() > 0 && H(0, 0) > 0) ? Eigen::Vector2d(H.ldlt().solve(-g))
                                                                 : Eigen::Vector2d(Gn.ldlt().solve(-g));
    const double lim = 0.3;  // keep Newton local
    if (step.norm() > lim) step *= lim / step.norm();
    th += step[0];
    ph += step[1];
    if (step.norm() < 1e-13) return true;
  }
  return false;
}
}  // namespace

sh::ShVector rotate_for_closest_point(const sh::ShVector& x) {
  const sh::ShTransform tr(x[0].p);
  return sh::rotate(tr, x, quarter_turn());
}

ClosestPoint closest_point(const sh::ShVector& x, const Eigen::Vector3d& t, double theta0, double phi0,
                           const sh::ShVector* rotated) {
  const bool polar = std::sin(theta0) < std::sin(0.6);
  double th = theta0, ph = phi0;
  bool ok = false;
  Eigen::Vector3d n;
  if (!polar) {
    ok = newton(x, t, th, ph);
    const sh::PointDerivatives d = sh::evaluate_derivatives(x, th, ph);
    n = d.x_t.cross(d.x_p);
  } else {
    sh::ShVector own;
    if (!rotated) {
      own = rotate_for_closest_point(x);
      rotated = &own;
    }
    // parameters in the rotated frame: y = R^T u(theta0, phi0)
    const Eigen::Matrix3d R = quarter_turn();
    const Eigen::Vector3d u(std::sin(theta0) * std::cos(phi0), std::sin(theta0) * std::sin(phi0), std::cos(theta0));
    double tr_, pr_;
    sh::to_spherical(R.transpose() * u, tr_, pr_);
    ok = newton(*rotated, t, tr_, pr_);
    const Eigen::Vector3d y(std::sin(tr_) * std::cos(pr_), std::sin(tr_) * std::sin(pr_), std::cos(tr_));
    sh::to_spherical(R * y, th, ph);
    const sh::PointDerivatives dr = sh::evaluate_derivatives(*rotated, tr_, pr_);  // regular there
    n = dr.x_t.cross(dr.x_p);
  }
  n.normalize();
  std::vector<double> xv;
  sh::evaluate({&x[0], &x[1], &x[2]}, th, ph, xv);
  const Eigen::Vector3d xs(xv[0], xv[1], xv[2]);
  ClosestPoint c;
  c.theta = th;
  c.phi = ph;
  c.x = xs;
  c.n = n;
  c.distance = (t - xs).dot(n);
  c.converged = ok;
  return c;
}

}  // namespace bics::surface
