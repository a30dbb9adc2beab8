// Geometry of SH surfaces against exact values (docs/theory.md section 10).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "bics/surface/shapes.hpp"
#include "bics/surface/surface.hpp"
#include "support/convergence.hpp"

using namespace bics;
using surface::Surface;
namespace shapes = surface::shapes;
constexpr double pi = std::numbers::pi;

TEST_CASE("Sphere: curvatures, normal, area, volume, centroid exact at every p", "[surface]") {
  const double a = 1.7;
  const Eigen::Vector3d c0(0.3, -0.2, 0.5);
  for (int p : {4, 8, 16, 32}) {
    sh::ShTransform tr(p);
    const Surface s(tr, shapes::sphere(p, a, c0));
    INFO("p = " << p);
    CHECK((s.mean_curvature() + 1.0 / a).abs().maxCoeff() < 1e-12);  // H = -1/a (outward normal)
    CHECK((s.gaussian_curvature() - 1.0 / (a * a)).abs().maxCoeff() < 1e-12);
    for (int k = 0; k < 3; ++k) {
      INFO("normal error " << (s.normal()[k] - (s.position()[k] - c0[k]) / a).abs().maxCoeff());
      // round-off next to the poles grows like eps/sin(theta_1) ~ eps p
      CHECK((s.normal()[k] - (s.position()[k] - c0[k]) / a).abs().maxCoeff() < 1e-14 * (p + 1));
    }
    CHECK(s.area() == Approx(4 * pi * a * a).epsilon(1e-14));
    CHECK(s.volume() == Approx(4 * pi * a * a * a / 3).epsilon(1e-14));
    CHECK((s.centroid() - c0).norm() < 1e-14);
    CHECK(s.reduced_volume() == Approx(1.0).epsilon(1e-14));
  }
}

TEST_CASE("Ellipsoid (1, 0.8, 0.6): area and volume converge spectrally to the exact values", "[surface]") {
  const double A = shapes::ellipsoid_area(1, 0.8, 0.6), V = 4 * pi / 3 * 0.48;
  for (bool radial : {false, true}) {
    std::vector<double> ps, eA, eV;
    for (int p = 6; p <= 24; p += 2) {
      sh::ShTransform tr(p);
      const Surface s(tr, radial ? shapes::ellipsoid_radial(p, 1, 0.8, 0.6) : shapes::ellipsoid(p, 1, 0.8, 0.6));
      ps.push_back(p);
      eA.push_back(std::abs(s.area() - A) / A);
      eV.push_back(std::abs(s.volume() - V) / V);
    }
    INFO((radial ? "radial" : "parametric") << ": area error " << eA.front() << " -> " << eA.back() << ", volume error "
                                            << eV.front() << " -> " << eV.back());
    // p = 24: the required bound for the standard (parametric) ellipsoid; the radial one also
    // carries the representation error of a non-band-limited map (measured 2.9e-11)
    CHECK(eA.back() < (radial ? 1e-10 : 1e-11));
    CHECK(eV.back() < (radial ? 1e-10 : 1e-11));
    CHECK(bics::test::log10_slope(ps, eA, 1e-14) < -0.4);
    CHECK(bics::test::log10_slope(ps, eV, 1e-14) < -0.4);
    CHECK(bics::test::decays_geometrically(eA, 0.6, 1e-13));
  }
  // the exact ellipsoid volume is also the exact volume of its degree-1 parametrization
  sh::ShTransform tr(4);
  CHECK(Surface(tr, shapes::ellipsoid(4, 1, 0.8, 0.6)).volume() == Approx(V).epsilon(1e-14));
}

TEST_CASE("Gauss-Bonnet: int K dA = 4 pi, converging spectrally", "[surface]") {
  const auto rbc = shapes::rbc_reference(48, 0.64);
  for (int which = 0; which < 2; ++which) {
    std::vector<double> ps, err;
    for (int p = 8; p <= 32; p += 4) {
      sh::ShTransform tr(p);
      const sh::ShVector x = which == 0 ? shapes::ellipsoid_radial(p, 1, 0.8, 0.6) : sh::resample(rbc, p);
      const Surface s(tr, x);
      ps.push_back(p);
      err.push_back(std::abs(s.integrate(s.gaussian_curvature()) - 4 * pi));
    }
    INFO((which == 0 ? "ellipsoid-radial" : "rbc") << ": " << err.front() << " -> " << err.back());
    // measured at p = 32: 3.6e-10 (ellipsoid), 3.3e-8 (RBC: the rim's high curvature slows the rate)
    CHECK(err.back() < (which == 0 ? 1e-9 : 1e-7));
    CHECK(bics::test::log10_slope(ps, err, 1e-13) < -0.25);
  }
}

TEST_CASE("Mean curvature of the radially parametrized ellipsoid converges spectrally", "[surface]") {
  const Eigen::Vector3d ax(1, 0.8, 0.6);
  std::vector<double> ps, err;
  for (int p = 8; p <= 32; p += 4) {
    sh::ShTransform tr(p);
    const Surface s(tr, shapes::ellipsoid_radial(p, ax[0], ax[1], ax[2]));
    double e = 0;
    for (int i = 0; i < tr.grid().nlat(); ++i)
      for (int k = 0; k < tr.grid().nlon(); ++k) {
        // exact H at the exact point on the ray of (theta_i, phi_k)
        const double t = tr.grid().theta(i), f = tr.grid().phi(k);
        const Eigen::Vector3d u(std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), std::cos(t));
        const Eigen::Vector3d x = u / u.cwiseQuotient(ax).norm();
        const double h = 1 / x.cwiseQuotient(ax.cwiseProduct(ax)).norm();
        const double H = std::pow(h, 3) * (x.squaredNorm() - ax.squaredNorm()) / (2 * std::pow(ax.prod(), 2));
        e = std::max(e, std::abs(s.mean_curvature()(i, k) - H));
      }
    ps.push_back(p);
    err.push_back(e);
  }
  INFO(err.front() << " -> " << err.back());
  CHECK(err.back() < 1e-7);  // measured 1.8e-8 at p = 32
  CHECK(bics::test::log10_slope(ps, err, 1e-12) < -0.25);
}

TEST_CASE("Laplace-Beltrami: eigenvalues -l(l+1) on the unit sphere, -l(l+1)/a^2 on radius a", "[surface]") {
  const int p = 16;
  sh::ShTransform tr(p);
  for (double a : {1.0, 2.0}) {
    const Surface s(tr, shapes::sphere(p, a));
    double worst = 0;
    for (int l = 0; l <= p; ++l)
      for (int m = 0; m <= l; ++m) {
        sh::ShCoeffs c(p);
        c(l, m) = {0.3, m == 0 ? 0.0 : -0.7};
        const sh::GridField f = tr.synthesize(c);
        const sh::GridField lf = s.laplace_beltrami(f);
        worst = std::max(worst, (lf + l * (l + 1.0) / (a * a) * f).abs().maxCoeff() / (l * (l + 1.0) + 1.0));
      }
    INFO("a = " << a);
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("Laplace-Beltrami of the position is 2 H n, converging spectrally on an ellipsoid", "[surface]") {
  std::vector<double> ps, err;
  for (int p = 8; p <= 32; p += 4) {
    sh::ShTransform tr(p);
    const Surface s(tr, shapes::ellipsoid(p, 1, 0.8, 0.6));
    double e = 0;
    for (int k = 0; k < 3; ++k)
      e = std::max(e, (s.laplace_beltrami(s.position()[k]) - 2 * s.mean_curvature() * s.normal()[k]).abs().maxCoeff());
    ps.push_back(p);
    err.push_back(e);
  }
  INFO(err.front() << " -> " << err.back());
  CHECK(err.front() < 1e-11);  // x is band-limited (degree 1): exact at any p
  CHECK(err.back() < 1e-11);
}

TEST_CASE("Laplace-Beltrami of a non-band-limited field converges spectrally", "[surface]") {
  // on the unit sphere, Lap_s exp(z) = exp(z) (1 - z^2 - 2 z), since Lap_s z = -2 z, |grad_s z|^2 = 1 - z^2
  std::vector<double> ps, err;
  for (int p = 4; p <= 20; p += 2) {
    sh::ShTransform tr(p);
    const Surface s(tr, shapes::sphere(p));
    const sh::GridField z = s.position()[2];
    const sh::GridField lap = s.laplace_beltrami(z.exp());
    err.push_back((lap - z.exp() * (1.0 - z * z - 2.0 * z)).abs().maxCoeff());
    ps.push_back(p);
  }
  INFO(err.front() << " -> " << err.back());
  // a second derivative: round-off ~ eps p^2 |f| reaches 1e-12 by p = 20, so the fit stops at 1e-11
  CHECK(bics::test::log10_slope(ps, err, 1e-11) < -0.5);
  CHECK(bics::test::decays_geometrically(err, 0.5, 1e-11));
  CHECK(err.back() < 1e-10);
}

TEST_CASE("Surface gradient of z on the unit sphere is the tangential part of e_z", "[surface]") {
  const int p = 12;
  sh::ShTransform tr(p);
  const Surface s(tr, shapes::sphere(p));
  const sh::GridVector g = s.surface_gradient(s.position()[2]);
  for (int k = 0; k < 3; ++k) {
    const sh::GridField exact = (k == 2 ? 1.0 : 0.0) - s.normal()[2] * s.normal()[k];
    CHECK((g[k] - exact).abs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("Ellipsoid second moment and inertia tensor are exact", "[surface]") {
  const int p = 16;
  sh::ShTransform tr(p);
  const double a = 1, b = 0.8, c = 0.6, V = 4 * pi / 3 * a * b * c;
  const Eigen::Vector3d shift(0.1, 0.2, -0.3);
  const Surface s(tr, shapes::transformed(shapes::ellipsoid(p, a, b, c), Eigen::Matrix3d::Identity(), shift));
  const Eigen::Matrix3d S = s.second_moment();
  CHECK(S(0, 0) == Approx(V * a * a / 5).epsilon(1e-13));
  CHECK(S(1, 1) == Approx(V * b * b / 5).epsilon(1e-13));
  CHECK(S(2, 2) == Approx(V * c * c / 5).epsilon(1e-13));
  CHECK(std::abs(S(0, 1)) + std::abs(S(0, 2)) + std::abs(S(1, 2)) < 1e-14);
  const Eigen::Matrix3d I = s.inertia_tensor();
  CHECK(I(0, 0) == Approx(V * (b * b + c * c) / 5).epsilon(1e-13));
  CHECK((s.centroid() - shift).norm() < 1e-14);
}

TEST_CASE("Upsampled evaluation: order-p coefficients on a finer grid integrate more accurately", "[surface]") {
  const double A = shapes::ellipsoid_area(1, 0.8, 0.6);
  const sh::ShVector x = shapes::ellipsoid(8, 1, 0.8, 0.6);
  sh::ShTransform t8(8), t24(24);
  const double e8 = std::abs(Surface(t8, x).area() - A), e24 = std::abs(Surface(t24, x).area() - A);
  INFO(e8 << " vs " << e24);
  CHECK(e24 < 1e-3 * e8);
}
