#include "bics/quadrature/near.hpp"

#include <cmath>
#include <numbers>

#include "bics/util/error.hpp"
#include "bics/util/log.hpp"

namespace bics::quadrature {

namespace {
constexpr double inv8pi = 1.0 / (8.0 * std::numbers::pi);
constexpr int n_off = 8;  // off-surface interpolation points

double lagrange(const double* s, const Eigen::Vector3d* v, int n, double d, int c) {
  double out = 0.0;
  for (int a = 0; a < n; ++a) {
    double l = 1.0;
    for (int b = 0; b < n; ++b)
      if (b != a) l *= (d - s[b]) / (s[a] - s[b]);
    out += l * v[a][c];
  }
  return out;
}
}  // namespace

double default_near_zone(const surface::Surface& s_q) { return 4.0 * std::sqrt(s_q.area() / s_q.grid().size()); }

NearField::NearField(const SingularQuadrature& sq, const sh::ShTransform& tq, const sh::ShVector& x, double delta)
    : sq_(sq), tq_(tq), x_(x), delta_(delta) {
  require(x[0].p == sq.order(), "near field: the surface must have the singular quadrature's order");
  require(delta > 0, "near field: the near-zone width must be positive");
  const sh::ShTransform tp(sq.order());
  const surface::Surface sp(tp, x);
  J_ = tp.analyze(sp.area_element());
  sh::GridVector N;
  for (int c = 0; c < 3; ++c) N[c] = sp.normal()[c] * sp.area_element();
  N_ = tp.analyze(N);
  src_ = surface_sources(surface::Surface(tq, x));
  x_rot_ = surface::rotate_for_closest_point(x);
}

template <class Smooth, class OnSurface>
Points NearField::evaluate(const Points& targets, Smooth&& smooth, OnSurface&& on_surface) const {
  Points u(targets.rows(), 3);
  near_ = 0;
  const sh::ShGrid& g = tq_.grid();
  for (Eigen::Index t = 0; t < targets.rows(); ++t) {
    const Eigen::Vector3d xt = targets.row(t).transpose();
    Eigen::Index nearest = 0;
    const double dmin = (src_.x.rowwise() - xt.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
    if (std::sqrt(dmin) >= delta_) {
      u.row(t) = smooth(xt).transpose();
      continue;
    }
    ++near_;
    log::Scope scope(log::event("QuadNearSingular"));
    const int i = int(nearest) / g.nlon(), k = int(nearest) % g.nlon();
    const surface::ClosestPoint cp = surface::closest_point(x_, xt, g.theta(i), g.phi(k), &x_rot_);
    require(cp.distance > -1e-10, "a target lies inside another cell (signed distance " + std::to_string(cp.distance) +
                                      "): cells overlap; reduce dt or check the initial positions");
    double s[n_off + 1];
    Eigen::Vector3d v[n_off + 1];
    s[0] = 0.0;
    v[0] = on_surface(cp);
    for (int a = 1; a <= n_off; ++a) {
      s[a] = delta_ * (1.0 + 0.5 * (a - 1));
      v[a] = smooth(Eigen::Vector3d(cp.x + s[a] * cp.n));
    }
    const double d = std::max(cp.distance, 0.0);
    for (int c = 0; c < 3; ++c) u(t, c) = lagrange(s, v, n_off + 1, d, c);
  }
  return u;
}

Points NearField::single_layer(const sh::ShVector& f, const Points& targets) const {
  const Points q = weighted(to_points(tq_.synthesize(sh::resample(f, tq_.order()))), src_.w);
  return evaluate(
      targets, [&](const Eigen::Vector3d& y) { return Eigen::Vector3d(kernels::stokeslet_sum(y, src_.x, q) * inv8pi); },
      [&](const surface::ClosestPoint& cp) { return sq_.single_layer_at(x_, J_, f, cp.theta, cp.phi); });
}

Points NearField::double_layer(const sh::ShVector& uc, const Points& targets) const {
  const Points m = weighted(to_points(tq_.synthesize(sh::resample(uc, tq_.order()))), src_.w);
  return evaluate(
      targets,
      [&](const Eigen::Vector3d& y) { return Eigen::Vector3d(kernels::stresslet_sum(y, src_.x, src_.n, m) * inv8pi); },
      [&](const surface::ClosestPoint& cp) {
        std::vector<double> u0;
        sh::evaluate({&uc[0], &uc[1], &uc[2]}, cp.theta, cp.phi, u0);
        return Eigen::Vector3d(sq_.double_layer_at(x_, N_, uc, cp.theta, cp.phi) +
                               0.5 * Eigen::Vector3d(u0[0], u0[1], u0[2]));
      });
}

}  // namespace bics::quadrature
