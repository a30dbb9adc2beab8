// On-surface layer potentials against exact sphere identities (docs/theory.md section 10)
// and their spectral convergence on non-spherical shapes.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>

#include "bics/quadrature/singular.hpp"
#include "bics/quadrature/sources.hpp"
#include "bics/surface/shapes.hpp"
#include "support/convergence.hpp"

using namespace bics;
using quadrature::Points;
namespace shapes = surface::shapes;
constexpr double pi = std::numbers::pi;

namespace {
// coefficients of the vector field g(x) sampled at the surface's grid points
sh::ShVector density(const surface::Surface& s, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& g) {
  sh::GridVector f = s.position();
  for (Eigen::Index j = 0; j < f[0].size(); ++j) {
    const Eigen::Vector3d v = g({s.position()[0](j), s.position()[1](j), s.position()[2](j)});
    for (int c = 0; c < 3; ++c) f[c](j) = v[c];
  }
  return s.transform().analyze(f);
}
double max_row_error(const Points& a, const Points& b) { return (a - b).rowwise().norm().maxCoeff(); }
Points field_points(const surface::Surface& s, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& g) {
  Points p(s.grid().size(), 3);
  for (Eigen::Index j = 0; j < p.rows(); ++j)
    p.row(j) = g({s.position()[0](j), s.position()[1](j), s.position()[2](j)}).transpose();
  return p;
}
}  // namespace

TEST_CASE("Single layer on a sphere: uniform, rotational and normal densities", "[quadrature]") {
  const int p = 16;
  const quadrature::SingularQuadrature sq(p, p);
  for (double a : {1.0, 0.7}) {
    sh::ShTransform tr(p);
    const surface::Surface s(tr, shapes::sphere(p, a, Eigen::Vector3d(0.3, -0.1, 0.2)));
    const Eigen::Vector3d c(0.3, -0.1, 0.2), U(0.4, -1.1, 0.7), e(0.2, 0.5, -0.9);
    // translating rigid sphere: uniform traction 3U/(2a) gives velocity U (drag 6 pi a U)
    const Points u =
        sq.single_layer(s, density(s, [&](const Eigen::Vector3d&) { return Eigen::Vector3d(1.5 * U / a); }));
    CHECK(max_row_error(u, field_points(s, [&](const Eigen::Vector3d&) { return U; })) < 1e-10);
    // rotating rigid sphere: density 3 (e x (x - c))/a gives velocity e x (x - c) (torque 8 pi a^3 e)
    const Points ur = sq.single_layer(
        s, density(s, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(3.0 / a * e.cross(x - c)); }));
    CHECK(max_row_error(
              ur, field_points(s, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(e.cross(x - c)); })) < 1e-10);
    // normal density: zero velocity on the sphere
    const Points un =
        sq.single_layer(s, density(s, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d((x - c) / a); }));
    CHECK(un.rowwise().norm().maxCoeff() < 1e-10);
  }
}

TEST_CASE("Double layer of a rigid-body motion on a surface is minus half of it", "[quadrature]") {
  const int p = 16;
  const quadrature::SingularQuadrature sq(p, p);
  sh::ShTransform tr(p);
  const Eigen::Vector3d U(0.4, -1.1, 0.7), e(0.2, 0.5, -0.9);
  auto rigid = [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(U + e.cross(x)); };
  for (const sh::ShVector& x : {shapes::sphere(p, 1.3), shapes::ellipsoid(p, 1.0, 0.8, 0.6)}) {
    const surface::Surface s(tr, x);
    const Points u = sq.double_layer(s, density(s, rigid));
    const Points expect = -0.5 * field_points(s, rigid);
    INFO("max error " << max_row_error(u, expect));
    CHECK(max_row_error(u, expect) < 1e-7);
  }
}

TEST_CASE("On-surface quadrature converges spectrally on an ellipsoid and an RBC", "[quadrature][slow]") {
  // Smooth density; the velocity, analyzed on each grid, is compared at fixed points with a finer
  // reference. Rotated grid: q = p for the ellipsoid; q = 2p for the RBC, whose rim needs the finer
  // rotated grid (measured with q = p at p = 24: 2e-5 single, 7e-4 double layer).
  auto g = [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(1.0 + 0.3 * x.y(), std::sin(x.x()), 0.5 * x.z() * x.z());
  };
  struct Case {
    std::string name;
    std::function<sh::ShVector(int)> make;
    int q_factor, pref;
    double bound_single, bound_double;
  };
  // bounds at p = 24; measured: ellipsoid 5.2e-12 / 1.2e-14 (against p = 36), RBC 2.6e-6 / 4.2e-6 (p = 32)
  const std::vector<Case> cases = {
      {"ellipsoid", [](int p) { return shapes::ellipsoid(p, 1.0, 0.8, 0.6); }, 1, 36, 1e-10, 1e-10},
      {"rbc", [](int p) { return shapes::rbc_reference(p, 0.64); }, 2, 32, 1e-5, 2e-5}};
  for (const Case& c : cases) {
    for (bool dl : {false, true}) {
      auto velocity = [&](int p) {
        sh::ShTransform tr(p);
        const surface::Surface s(tr, c.make(p));
        const quadrature::SingularQuadrature sq(p, c.q_factor * p);
        const Points u = dl ? sq.double_layer(s, density(s, g)) : sq.single_layer(s, density(s, g));
        return tr.analyze(quadrature::to_grid(u, tr.grid().nlat(), tr.grid().nlon()));
      };
      const sh::ShVector ref = velocity(c.pref);
      std::vector<double> ps, errs;
      for (int p = 8; p <= 24; p += 4) {
        const sh::ShVector u = velocity(p);
        double e = 0;
        for (double t : {0.2, 1.0, 1.6, 2.5})
          for (double f : {0.3, 2.0, 4.4}) e = std::max(e, (sh::evaluate(u, t, f) - sh::evaluate(ref, t, f)).norm());
        ps.push_back(p);
        errs.push_back(e);
      }
      std::ostringstream list;
      for (double e : errs) list << " " << e;
      INFO(c.name << (dl ? " double" : " single") << " layer: errors" << list.str());
      CHECK(bics::test::log10_slope(ps, errs, 1e-12) < -0.12);
      CHECK(errs.back() < (dl ? c.bound_double : c.bound_single));
    }
  }
}
