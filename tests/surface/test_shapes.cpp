// The paper's stress-free reference shapes (Shen et al. 2018: nu = 0.98 capsule, nu = 0.64 RBC).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "bics/surface/shapes.hpp"
#include "bics/surface/surface.hpp"
#include "bics/util/error.hpp"

using namespace bics;
using surface::Surface;
namespace shapes = surface::shapes;
constexpr double pi = std::numbers::pi;

TEST_CASE("Capsule reference: prolate spheroid with the requested reduced volume and unit area radius", "[surface]") {
  for (double nu : {0.98, 0.9, 0.75}) {
    const int p = 32;
    sh::ShTransform tr(p);
    const Surface s(tr, shapes::capsule_reference(p, nu));
    INFO("nu = " << nu);
    CHECK(std::abs(s.reduced_volume() - nu) < 1e-9);
    CHECK(std::abs(s.area() - 4 * pi) < 1e-9);
    CHECK(s.centroid().norm() < 1e-13);
    const Eigen::Vector2d ax = shapes::prolate_axes(nu);
    CHECK(ax[1] > ax[0]);
  }
  sh::ShTransform tr(4);
  CHECK(Surface(tr, shapes::capsule_reference(4, 1.0)).area() == Approx(4 * pi).epsilon(1e-14));
}

TEST_CASE("RBC reference: Evans-Fung shape with the requested reduced volume and unit area radius", "[surface]") {
  // the 1D meridian quadrature that sets the thickness, against the full SH geometry
  for (double nu : {0.64, 0.5, 0.72}) {
    const int p = 32;
    sh::ShTransform tr(p);
    const Surface s(tr, shapes::rbc_reference(p, nu));
    INFO("nu = " << nu);
    CHECK(std::abs(s.reduced_volume() - nu) < 1e-6);
    CHECK(std::abs(s.area() - 4 * pi) < 1e-6);
    CHECK(s.centroid().norm() < 1e-13);
    // biconcave: thinner at the axis than at the rim (dimple)
    const sh::ShVector& x = s.coefficients();
    const double z_axis = sh::evaluate(x[2], 0.0, 0.0), z_rim = sh::evaluate(x[2], 0.6, 0.0);
    if (nu < 0.7) CHECK(z_axis < z_rim);
  }
  // the published Evans-Fung coefficients give a reduced volume near the RBC value
  // (1D quadrature against the SH geometry of the published shape, h = 1)
  sh::ShTransform t48(48);
  CHECK(shapes::evans_fung_reduced_volume(1.0) ==
        Approx(Surface(t48, shapes::evans_fung(48, 1.0)).reduced_volume()).epsilon(1e-10));
}

TEST_CASE("Reference shapes refuse impossible requests with a message", "[surface]") {
  CHECK_THROWS_WITH(shapes::rbc_reference(4, 0.64), Catch::Contains("p >= 5"));
  CHECK_THROWS_WITH(shapes::rbc_reference(16, 0.98), Catch::Contains("capsule"));
  CHECK_THROWS_AS(shapes::capsule_reference(16, 1.2), bics::Error);
  CHECK_THROWS_AS(shapes::capsule_reference(16, 0.0), bics::Error);
}

TEST_CASE("Exact ellipsoid area reduces to the sphere and spheroid formulas", "[surface]") {
  CHECK(shapes::ellipsoid_area(2, 2, 2) == Approx(16 * pi).epsilon(1e-15));
  // prolate spheroid a = b = 1, c = 2
  const double e = std::sqrt(1 - 0.25);
  CHECK(shapes::ellipsoid_area(1, 1, 2) == Approx(2 * pi * (1 + 2 / e * std::asin(e))).epsilon(1e-13));
  // oblate spheroid a = b = 1, c = 0.5
  const double eo = std::sqrt(1 - 0.25);
  CHECK(shapes::ellipsoid_area(1, 1, 0.5) == Approx(2 * pi * (1 + (1 - eo * eo) / eo * std::atanh(eo))).epsilon(1e-13));
}
