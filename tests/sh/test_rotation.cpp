#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "bics/sh/rotation.hpp"
#include "support/convergence.hpp"
#include "support/random.hpp"

using namespace bics::sh;
using bics::test::random_coeffs;

namespace {
Eigen::Vector3d unit(double t, double f) { return {std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), std::cos(t)}; }
double at(const ShCoeffs& c, const Eigen::Vector3d& x) {
  double t, f;
  to_spherical(x, t, f);
  return evaluate(c, t, f);
}
}  // namespace

TEST_CASE("Rotation: pole_to maps the north pole to the target", "[sh]") {
  const Eigen::Matrix3d R = pole_to(1.2, 4.0);
  CHECK((R * Eigen::Vector3d::UnitZ() - unit(1.2, 4.0)).norm() < 1e-15);
  CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-15);
}

TEST_CASE("Rotation: g = f o R exactly, pole value, round trip at machine precision", "[sh]") {
  for (int p : {4, 8, 16, 32}) {
    ShTransform tr(p);
    const ShCoeffs f = random_coeffs(p, 3u + p);
    const double t0 = 0.77, f0 = 2.1;
    const Eigen::Matrix3d R = pole_to(t0, f0);
    const ShCoeffs g = rotate(tr, f, R);
    const double scale = f.c.cwiseAbs().maxCoeff() * (p + 1);
    INFO("p = " << p);
    CHECK(std::abs(evaluate(g, 0.0, 0.0) - evaluate(f, t0, f0)) < 1e-13 * scale);
    for (double t : {0.3, 1.9})
      for (double ph : {0.5, 5.0}) CHECK(std::abs(evaluate(g, t, ph) - at(f, R * unit(t, ph))) < 1e-13 * scale);
    const ShCoeffs back = rotate(tr, g, R.transpose());
    CHECK((back.c - f.c).cwiseAbs().maxCoeff() < 1e-13 * scale);
  }
}

TEST_CASE("Rotation of a smooth non-band-limited field converges spectrally", "[sh]") {
  auto f = [](const Eigen::Vector3d& x) { return 1.0 / (1.6 - x.x() - 0.4 * x.z()); };  // analytic near the sphere
  std::vector<double> ps, errs;
  const Eigen::Matrix3d R = pole_to(2.2, 0.4);
  for (int p = 4; p <= 28; p += 4) {
    ShTransform tr(p);
    const ShCoeffs c = tr.analyze(tr.grid().sample([&](double t, double ph) { return f(unit(t, ph)); }));
    const ShCoeffs g = rotate(tr, c, R);
    double e = 0;
    for (double t : {0.0, 0.5, 1.4, 2.6})
      for (double ph : {0.0, 1.0, 3.5}) e = std::max(e, std::abs(evaluate(g, t, ph) - f(R * unit(t, ph))));
    ps.push_back(p);
    errs.push_back(e);
  }
  INFO("errors " << errs.front() << " ... " << errs.back());
  CHECK(bics::test::decays_geometrically(errs, 0.5, 1e-12));
  CHECK(bics::test::log10_slope(ps, errs, 1e-13) < -0.15);
  CHECK(errs.back() < 1e-7);
}

TEST_CASE("LatitudeRotation: all targets of a latitude at once, equal to rotating each", "[sh]") {
  const int p = 10;
  ShTransform tr(p), quad(2 * p);  // rotated fields sampled on an upsampled grid
  const ShCoeffs f = random_coeffs(p, 99);
  const int lat = 3;
  LatitudeRotation rot(quad.grid(), p, tr.grid().theta(lat), tr.grid().nlon());
  std::vector<GridField> g;
  rot.values(f, g);
  REQUIRE(int(g.size()) == tr.grid().nlon());
  double worst = 0;
  for (int j = 0; j < tr.grid().nlon(); j += 5) {
    const ShCoeffs gj = rotate(tr, f, pole_to(tr.grid().theta(lat), tr.grid().phi(j)));
    worst = std::max(worst, (quad.synthesize(resample(gj, 2 * p)) - g[j]).abs().maxCoeff());
    // the pole of the rotated frame is the target
    CHECK(std::abs(evaluate(gj, 0.0, 0.0) - tr.synthesize(f)(lat, j)) < 1e-12);
  }
  CHECK(worst < 1e-12 * f.c.cwiseAbs().maxCoeff() * (p + 1));
}
