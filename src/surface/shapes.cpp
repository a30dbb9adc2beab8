#include "bics/surface/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "bics/sh/grid.hpp"
#include "bics/sh/transform.hpp"
#include "bics/util/error.hpp"

namespace bics::surface::shapes {

namespace {
constexpr double pi = std::numbers::pi;
constexpr double ef_c0 = 0.81 / 3.91, ef_c2 = 7.83 / 3.91, ef_c4 = -4.39 / 3.91;

// Bisection for a root of f on [lo, hi] (f(lo), f(hi) of opposite signs).
template <class F>
double bisect(F&& f, double lo, double hi, double tol = 1e-14) {
  double flo = f(lo);
  for (int it = 0; it < 200 && hi - lo > tol * std::max(1.0, std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi), fm = f(mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

double spheroid_nu(double a, double c) {  // axes (a, a, c)
  const double V = 4.0 * pi * a * a * c / 3.0;
  double A;
  if (std::abs(c - a) < 1e-14 * a) {
    A = 4.0 * pi * a * a;
  } else if (c > a) {
    const double e = std::sqrt(1.0 - a * a / (c * c));
    A = 2.0 * pi * a * a * (1.0 + c / (a * e) * std::asin(e));
  } else {
    const double e = std::sqrt(1.0 - c * c / (a * a));
    A = 2.0 * pi * a * a * (1.0 + (1.0 - e * e) / e * std::atanh(e));
  }
  return 3.0 * V / (4.0 * pi) * std::pow(A / (4.0 * pi), -1.5);
}
}  // namespace

sh::ShVector from_function(int p, const std::function<Eigen::Vector3d(double, double)>& x) {
  const sh::ShTransform tr(p);
  const sh::ShGrid& g = tr.grid();
  sh::GridVector f{g.zeros(), g.zeros(), g.zeros()};
  for (int i = 0; i < g.nlat(); ++i)
    for (int k = 0; k < g.nlon(); ++k) {
      const Eigen::Vector3d v = x(g.theta(i), g.phi(k));
      for (int c = 0; c < 3; ++c) f[c](i, k) = v[c];
    }
  return tr.analyze(f);
}

sh::ShVector transformed(const sh::ShVector& x, const Eigen::Matrix3d& A, const Eigen::Vector3d& b) {
  sh::ShVector y{sh::ShCoeffs(x[0].p), sh::ShCoeffs(x[0].p), sh::ShCoeffs(x[0].p)};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) y[r].c += A(r, c) * x[c].c;
    y[r](0, 0) += b[r] * std::sqrt(4.0 * pi);  // Y_00 = 1/sqrt(4 pi)
  }
  return y;
}

sh::ShVector mapped(const sh::ShVector& x, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& map) {
  const sh::ShTransform tr(x[0].p);
  const sh::GridVector g = tr.synthesize(x);
  sh::GridVector y = g;
  for (Eigen::Index j = 0; j < g[0].size(); ++j) {
    const Eigen::Vector3d v = map(Eigen::Vector3d(g[0](j), g[1](j), g[2](j)));
    for (int c = 0; c < 3; ++c) y[c](j) = v[c];
  }
  return tr.analyze(y);
}

sh::ShVector smoothly_deformed(const sh::ShVector& x, double a) {
  return mapped(x, [a](const Eigen::Vector3d& v) {
    return Eigen::Vector3d(v.x() + a * (std::sin(1.3 * v.y() + 0.2) + 0.8 * v.x()),
                           v.y() + a * (std::cos(0.7 * v.x()) - 1.0 - 0.4 * v.y()),
                           v.z() + a * std::sin(v.x() + v.y()));
  });
}

sh::ShVector sphere(int p, double radius, const Eigen::Vector3d& center) {
  return transformed(ellipsoid(p, radius, radius, radius), Eigen::Matrix3d::Identity(), center);
}

sh::ShVector ellipsoid(int p, double a, double b, double c) {
  return from_function(p, [=](double t, double f) {
    return Eigen::Vector3d(a * std::sin(t) * std::cos(f), b * std::sin(t) * std::sin(f), c * std::cos(t));
  });
}

sh::ShVector ellipsoid_radial(int p, double a, double b, double c) {
  return from_function(p, [=](double t, double f) {
    const Eigen::Vector3d u(std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), std::cos(t));
    const double r = 1.0 / std::sqrt(u.x() * u.x() / (a * a) + u.y() * u.y() / (b * b) + u.z() * u.z() / (c * c));
    return Eigen::Vector3d(r * u);
  });
}

sh::ShVector evans_fung(int p, double h) {
  require(p >= 5, "the Evans-Fung RBC shape needs spherical-harmonic order p >= 5 (got " + std::to_string(p) + ")");
  return from_function(p, [=](double t, double f) {
    const double s2 = std::sin(t) * std::sin(t);
    const double z = 0.5 * h * std::cos(t) * (ef_c0 + ef_c2 * s2 + ef_c4 * s2 * s2);
    return Eigen::Vector3d(std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), z);
  });
}

namespace {
// Area and volume of the Evans-Fung surface of revolution by Gauss quadrature along the
// meridian (r(s), z(s)), s in [0, pi]: A = 2 pi int r |x'| ds, V = -pi int r^2 z' ds.
void evans_fung_area_volume(double h, double& A, double& V) {
  std::vector<double> s, w;
  sh::gauss_legendre(400, s, w);
  A = V = 0.0;
  for (std::size_t q = 0; q < s.size(); ++q) {
    const double t = 0.5 * pi * (s[q] + 1.0), wq = 0.5 * pi * w[q];
    const double st = std::sin(t), ct = std::cos(t), s2 = st * st;
    const double poly = ef_c0 + ef_c2 * s2 + ef_c4 * s2 * s2;
    const double dpoly = (2.0 * ef_c2 + 4.0 * ef_c4 * s2) * st * ct;
    const double dz = 0.5 * h * (-st * poly + ct * dpoly);
    A += wq * 2.0 * pi * st * std::hypot(ct, dz);
    V += -wq * pi * st * st * dz;
  }
}
}  // namespace

double evans_fung_reduced_volume(double h) {
  double A, V;
  evans_fung_area_volume(h, A, V);
  return 3.0 * V / (4.0 * pi) * std::pow(A / (4.0 * pi), -1.5);
}

sh::ShVector rbc_reference(int p, double nu) {
  require(nu >= 0.3 && nu <= 0.74,
          "RBC reduced volume must lie in [0.3, 0.74] (got " + std::to_string(nu) +
              "); the Evans-Fung family reaches at most 0.743, use a capsule for rounder cells");
  // nu(h) increases monotonically on [0.01, 2], from 0.01 to 0.7430 (its maximum, near h = 2.05)
  const double h = bisect([&](double x) { return evans_fung_reduced_volume(x) - nu; }, 0.01, 2.0);
  double A, V;
  evans_fung_area_volume(h, A, V);
  const double scale = 1.0 / std::sqrt(A / (4.0 * pi));  // unit area radius
  return transformed(evans_fung(p, h), scale * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
}

Eigen::Vector2d prolate_axes(double nu) {
  require(nu > 0.0 && nu <= 1.0, "capsule reduced volume must lie in (0, 1] (got " + std::to_string(nu) + ")");
  double ratio = 1.0;  // c/a
  if (nu < 1.0) ratio = bisect([&](double q) { return spheroid_nu(1.0, q) - nu; }, 1.0, 1e4);
  // unit area radius: scale (1, ratio) so that A = 4 pi
  const double e = ratio > 1.0 ? std::sqrt(1.0 - 1.0 / (ratio * ratio)) : 0.0;
  const double A1 = ratio > 1.0 ? 2.0 * pi * (1.0 + ratio / e * std::asin(e)) : 4.0 * pi;
  const double a = 1.0 / std::sqrt(A1 / (4.0 * pi));
  return {a, a * ratio};
}

sh::ShVector capsule_reference(int p, double nu) {
  const Eigen::Vector2d ax = prolate_axes(nu);
  return ellipsoid(p, ax[0], ax[0], ax[1]);
}

double ellipsoid_area(double a, double b, double c) {
  // sort a >= b >= c
  double s[3] = {a, b, c};
  std::sort(s, s + 3, [](double x, double y) { return x > y; });
  a = s[0];
  b = s[1];
  c = s[2];
  if (a - c < 1e-15 * a) return 4.0 * pi * a * a;
  const double phi = std::acos(c / a);
  const double k2 = a * a * (b * b - c * c) / (b * b * (a * a - c * c));
  const double k = std::sqrt(std::clamp(k2, 0.0, 1.0));
  const double sp = std::sin(phi), cp = std::cos(phi);
  return 2.0 * pi * c * c + 2.0 * pi * a * b / sp * (std::ellint_2(k, phi) * sp * sp + std::ellint_1(k, phi) * cp * cp);
}

}  // namespace bics::surface::shapes
