#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "bics/surface/closest_point.hpp"
#include "bics/surface/shapes.hpp"
#include "bics/surface/surface.hpp"

using namespace bics;

TEST_CASE("Closest point on a surface: foot of the normal, poles included", "[surface]") {
  const int p = 12;
  const sh::ShVector x = surface::shapes::smoothly_deformed(surface::shapes::ellipsoid(p, 1.0, 0.8, 0.6), 0.1);
  const sh::ShVector xr = surface::rotate_for_closest_point(x);
  sh::ShTransform tr(2 * p);
  const surface::Surface s(tr, x);
  std::mt19937 gen(5);
  std::uniform_int_distribution<int> node(0, tr.grid().size() - 1);
  std::uniform_real_distribution<double> dist(-0.1, 0.3), jitter(-0.05, 0.05);
  double worst_perp = 0, worst_dist = 0;
  int failures = 0;
  for (int k = 0; k < 200; ++k) {
    // a target off a random grid point, including the pole rows
    const int j = k < 20 ? (k % 2 ? k : tr.grid().size() - 1 - k) : node(gen);  // first: the pole rows
    const int i = j / tr.grid().nlon(), c = j % tr.grid().nlon();
    const Eigen::Vector3d x0(s.position()[0](i, c), s.position()[1](i, c), s.position()[2](i, c));
    const Eigen::Vector3d n0(s.normal()[0](i, c), s.normal()[1](i, c), s.normal()[2](i, c));
    const double d = dist(gen);
    const Eigen::Vector3d t = x0 + d * n0 + Eigen::Vector3d(jitter(gen), jitter(gen), jitter(gen)) * 0.2;
    const surface::ClosestPoint cp = surface::closest_point(x, t, tr.grid().theta(i), tr.grid().phi(c), &xr);
    failures += cp.converged ? 0 : 1;
    worst_perp = std::max(worst_perp, (t - cp.x).cross(cp.n).norm());
    // no grid point of the fine surface is closer than the closest point
    double best = 1e300;
    for (Eigen::Index q = 0; q < s.position()[0].size(); ++q)
      best = std::min(best, (Eigen::Vector3d(s.position()[0](q), s.position()[1](q), s.position()[2](q)) - t).norm());
    worst_dist = std::max(worst_dist, std::abs(cp.distance) - best);
  }
  CHECK(failures == 0);
  CHECK(worst_perp < 1e-10);  // t - x* is along the normal
  CHECK(worst_dist < 1e-12);  // and no sampled surface point is closer
}

TEST_CASE("Gap between two surfaces: exact for spheres, overlaps negative, a capsule's gap symmetric", "[surface]") {
  const int p = 8;
  const sh::ShVector b = surface::shapes::sphere(p);
  // unit spheres along a direction off every grid axis, and along the pole of both
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0.7, 0.3, 0.648).normalized(), Eigen::Vector3d(0, 0, 1)}) {
    for (const double gap : {0.3, 0.05, 0.01}) {
      const sh::ShVector a = surface::shapes::sphere(p, 1.0, (2.0 + gap) * dir);
      for (const int q : {p, 2 * p}) {
        INFO("direction " << dir.transpose() << ", gap " << gap << ", q = " << q);
        CHECK(surface::min_signed_distance(a, b, q) == Approx(gap).margin(1e-9));
      }
    }
    // overlapping spheres: the deepest point of a in b lies 0.2 inside
    const sh::ShVector c = surface::shapes::sphere(p, 1.0, 1.8 * dir);
    CHECK(surface::min_signed_distance(c, b, p) == Approx(-0.2).margin(1e-9));
  }
  // between two deformed shapes the gap does not depend on which is sampled
  const sh::ShVector e = surface::shapes::rbc_reference(p);
  const sh::ShVector f = surface::shapes::mapped(e, [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(x.z() + 0.1, x.y() + 0.05, -x.x() + 1.9);  // turned a quarter about y, moved
  });
  const double g1 = surface::min_signed_distance(e, f, 2 * p), g2 = surface::min_signed_distance(f, e, 2 * p);
  INFO("RBC gap " << g1 << ", " << g2);
  CHECK(g1 > 0);
  CHECK(g1 == Approx(g2).margin(1e-8));
}

TEST_CASE("The extreme coordinate of a surface is exact, also where no grid point lies", "[surface]") {
  // a sphere of radius 1 at (0.3, -0.2, 0.1): its extremes along x are at the poles of a turned
  // frame; at odd p the grid has no point on the equator's extremes either
  for (int p : {5, 8}) {
    const sh::ShVector s = surface::shapes::sphere(p, 1.0, Eigen::Vector3d(0.3, -0.2, 0.1));
    CHECK(std::abs(surface::extreme_coordinate(s, 0, -1, p) - (0.3 - 1.0)) < 1e-12);
    CHECK(std::abs(surface::extreme_coordinate(s, 0, 1, p) - (0.3 + 1.0)) < 1e-12);
    CHECK(std::abs(surface::extreme_coordinate(s, 2, 1, p) - (0.1 + 1.0)) < 1e-12);  // at a pole of the grid
  }
  // an ellipsoid with semi-axes 1.3, 0.9, 0.7 turned by 30 degrees about z: the extent along x is
  // sqrt(a^2 cos^2 + b^2 sin^2)
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  const sh::ShVector e =
      surface::shapes::transformed(surface::shapes::ellipsoid(7, 1.3, 0.9, 0.7), R, Eigen::Vector3d::Zero());
  const double want = std::sqrt(1.3 * 1.3 * c * c + 0.9 * 0.9 * s * s);
  CHECK(std::abs(surface::extreme_coordinate(e, 0, 1, 7) - want) < 1e-10);
  CHECK(std::abs(surface::extreme_coordinate(e, 0, -1, 7) + want) < 1e-10);
}
