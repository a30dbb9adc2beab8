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

namespace bics::surface {

namespace {
// The frame in which a surface's parametrization is regular around the parameters (th, ph): the
// surface itself, or within 0.6 rad of a pole the surface turned a quarter about y, (th, ph) then
// changed to that frame's parameters of the same point.
struct RegularFrame {
  bool polar;
  sh::ShVector rotated;
  RegularFrame(const sh::ShVector& x, double& th, double& ph) : polar(std::sin(th) < std::sin(0.6)) {
    if (!polar) return;
    rotated = rotate_for_closest_point(x);
    const Eigen::Vector3d u(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    sh::to_spherical(quarter_turn().transpose() * u, th, ph);
  }
  const sh::ShVector& surface(const sh::ShVector& x) const { return polar ? rotated : x; }
};
}  // namespace

double min_signed_distance(const sh::ShVector& a, const sh::ShVector& b, int q, const Eigen::Vector3d& shift) {
  const sh::ShTransform ta(q), tb(b[0].p);
  const sh::GridVector xa = ta.synthesize(sh::resample(a, q));
  const sh::GridVector xb = tb.synthesize(b);
  const sh::ShVector b_rot = rotate_for_closest_point(b);
  const Eigen::Index na = xa[0].size(), nb = xb[0].size();
  // the sample of a nearest to b
  double best = 1e300;
  Eigen::Index k_best = -1;
  ClosestPoint c_best{};
  for (Eigen::Index k = 0; k < na; ++k) {
    const Eigen::Vector3d t = Eigen::Vector3d(xa[0](k), xa[1](k), xa[2](k)) + shift;
    Eigen::Index nearest = 0;
    double d2 = 1e300;
    for (Eigen::Index j = 0; j < nb; ++j) {
      const double d = (Eigen::Vector3d(xb[0](j), xb[1](j), xb[2](j)) - t).squaredNorm();
      if (d < d2) d2 = d, nearest = j;
    }
    // only points near b matter; far from b, Newton may stop at a point that is not the closest
    // and give the wrong sign
    if (std::sqrt(d2) > best + 0.5) continue;
    const int i = int(nearest) / tb.grid().nlon(), m = int(nearest) % tb.grid().nlon();
    const ClosestPoint cp = closest_point(b, t, tb.grid().theta(i), tb.grid().phi(m), &b_rot);
    if (cp.converged && cp.distance < best) best = cp.distance, k_best = k, c_best = cp;
  }
  if (k_best < 0) return best;
  // refined by a pattern search over a's parameters around that sample, in the frame where a's
  // parametrization is regular there (a itself, or a turned a quarter about y near its poles)
  double th = ta.grid().theta(int(k_best) / ta.grid().nlon()), ph = ta.grid().phi(int(k_best) % ta.grid().nlon());
  const RegularFrame frame(a, th, ph);
  const sh::ShVector& fa = frame.surface(a);
  double h = pi / (q + 1);  // the sample spacing
  for (int it = 0; it < 200 && h > 1e-8; ++it) {
    double t_next = th, p_next = ph;
    ClosestPoint c_next = c_best;
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j) {
        if (i == 0 && j == 0) continue;
        const double t1 = th + 0.5 * i * h, p1 = ph + 0.5 * j * h;
        const ClosestPoint cp = closest_point(b, sh::evaluate(fa, t1, p1) + shift, c_best.theta, c_best.phi, &b_rot);
        if (cp.converged && cp.distance < c_next.distance) t_next = t1, p_next = p1, c_next = cp;
      }
    if (c_next.distance < c_best.distance)
      th = t_next, ph = p_next, c_best = c_next;
    else
      h *= 0.3;
  }
  return c_best.distance;
}

double extreme_coordinate(const sh::ShVector& x, int axis, int sign, int q) {
  const sh::ShTransform t(q);
  const sh::GridVector g = t.synthesize(sh::resample(x, q));
  Eigen::Index k_best = 0;
  for (Eigen::Index k = 1; k < g[axis].size(); ++k)
    if (sign * g[axis](k) > sign * g[axis](k_best)) k_best = k;
  double th = t.grid().theta(int(k_best) / t.grid().nlon()), ph = t.grid().phi(int(k_best) % t.grid().nlon());
  const RegularFrame frame(x, th, ph);
  const sh::ShVector& f = frame.surface(x);
  double best = sign * sh::evaluate(f, th, ph)[axis];
  double h = pi / (q + 1);
  for (int it = 0; it < 400 && h > 1e-9; ++it) {
    double t_next = th, p_next = ph, v_next = best;
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j) {
        if (i == 0 && j == 0) continue;
        const double t1 = th + 0.5 * i * h, p1 = ph + 0.5 * j * h;
        const double v = sign * sh::evaluate(f, t1, p1)[axis];
        if (v > v_next) t_next = t1, p_next = p1, v_next = v;
      }
    if (v_next > best)
      th = t_next, ph = p_next, best = v_next;
    else
      h *= 0.5;
  }
  return sign * best;
}

}  // namespace bics::surface
