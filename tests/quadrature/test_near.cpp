// Near-singular evaluation against exact exterior fields: the Stokes flow past a translating
// sphere (the single layer of a uniform traction) and the vanishing exterior double layer of a
// rigid-body motion (docs/theory.md section 10).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>

#include "bics/quadrature/near.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;
using quadrature::Points;

namespace {
// Stokes flow past a sphere of radius 1 at the origin translating with U
Eigen::Vector3d stokes_sphere(const Eigen::Vector3d& U, const Eigen::Vector3d& x) {
  const double r = x.norm(), ur = U.dot(x);
  return 0.75 * (U / r + ur * x / std::pow(r, 3)) + 0.25 * (U / std::pow(r, 3) - 3.0 * ur * x / std::pow(r, 5));
}
}  // namespace

TEST_CASE("Near-singular single and double layers close to a sphere", "[quadrature]") {
  const int p = 12;
  const sh::ShVector x = surface::shapes::sphere(p);
  sh::ShTransform tp(p);
  const quadrature::SingularQuadrature sq(p, 2 * p);
  const Eigen::Vector3d U(0.3, -0.8, 0.5), e(0.1, 0.7, -0.4);
  // uniform traction 1.5 U: single layer = Stokes flow past the sphere moving with U
  sh::ShVector f{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
  for (int c = 0; c < 3; ++c) f[c](0, 0) = 1.5 * U[c] * std::sqrt(4 * std::numbers::pi);
  // rigid motion U + e x x as a double-layer density: zero outside
  sh::GridVector rg = surface::Surface(tp, x).position();
  for (Eigen::Index j = 0; j < rg[0].size(); ++j) {
    const Eigen::Vector3d v = U + e.cross(Eigen::Vector3d(rg[0](j), rg[1](j), rg[2](j)));
    for (int c = 0; c < 3; ++c) rg[c](j) = v[c];
  }
  const sh::ShVector uc = tp.analyze(rg);

  // near-field grids of order 4p and 6p; measured largest errors (distances 1e-4 ... 0.1):
  // single layer 3.1e-5 and 2.3e-6, double layer 1.2e-6 and 7.6e-7
  double worst[2] = {0, 0};
  for (int which = 0; which < 2; ++which) {
    const int qn = (which == 0 ? 4 : 6) * p;
    sh::ShTransform tq(qn);
    const double delta = quadrature::default_near_zone(surface::Surface(tq, x));
    const quadrature::NearField near(sq, tq, x, delta), plain(sq, tq, x, 1e-12);
    std::mt19937 gen(2);
    std::normal_distribution<double> N;
    std::ostringstream report;
    for (double d : {1e-4, 1e-3, 1e-2, 0.05, 0.1, 0.3}) {
      Points t(20, 3);
      for (int k = 0; k < 20; ++k) {
        const Eigen::Vector3d dir(N(gen), N(gen), N(gen));
        t.row(k) = ((1.0 + d) * dir.normalized()).transpose();
      }
      const Points us = near.single_layer(f, t), up = plain.single_layer(f, t), ud = near.double_layer(uc, t);
      double es = 0, ep = 0, ed = 0;
      for (int k = 0; k < 20; ++k) {
        const Eigen::Vector3d ex = stokes_sphere(U, t.row(k).transpose());
        es = std::max(es, (us.row(k).transpose() - ex).norm());
        ep = std::max(ep, (up.row(k).transpose() - ex).norm());
        ed = std::max(ed, ud.row(k).norm());
      }
      report << "q = " << qn << ", d = " << d << ": near " << es << " (smooth rule alone " << ep << "), double layer "
             << ed << "\n";
      INFO(report.str());
      CHECK(es < (which == 0 ? 1e-4 : 1e-5));
      CHECK(ed < 5e-6);
      if (d <= 0.01) CHECK(es < 1e-2 * ep);  // the smooth rule alone fails close to the surface
      worst[which] = std::max(worst[which], es);
    }
    CHECK(near.near_count() == 0);  // d = 0.3 lies outside the near zone
  }
  CHECK(worst[1] < 0.2 * worst[0]);  // finer near-field grid, smaller error
}
