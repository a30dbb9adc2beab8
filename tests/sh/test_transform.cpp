#include <catch2/catch.hpp>
#include <cmath>

#include "bics/sh/transform.hpp"
#include "bics/util/error.hpp"
#include "support/convergence.hpp"
#include "support/random.hpp"

using namespace bics::sh;
using bics::test::random_coeffs;

namespace {
double max_diff(const ShCoeffs& a, const ShCoeffs& b) { return (a.c - b.c).cwiseAbs().maxCoeff(); }

// f = x y + z^3 + x z... on the unit sphere, in angles (band-limited, degree 3), and its derivatives
struct Analytic {
  static double f(double t, double p) {
    const double s = std::sin(t), c = std::cos(t);
    return s * s * std::cos(p) * std::sin(p) + c * c * c + s * c * std::sin(p);
  }
  static double ft(double t, double p) {
    const double s = std::sin(t), c = std::cos(t);
    return 2 * s * c * std::cos(p) * std::sin(p) - 3 * c * c * s + (c * c - s * s) * std::sin(p);
  }
  static double fp(double t, double p) {
    const double s = std::sin(t), c = std::cos(t);
    return s * s * std::cos(2 * p) + s * c * std::cos(p);
  }
  static double ftt(double t, double p) {
    const double s = std::sin(t), c = std::cos(t);
    return 2 * (c * c - s * s) * std::cos(p) * std::sin(p) + 6 * c * s * s - 3 * c * c * c - 4 * s * c * std::sin(p);
  }
  static double ftp(double t, double p) {
    const double s = std::sin(t), c = std::cos(t);
    return 2 * s * c * std::cos(2 * p) + (c * c - s * s) * std::cos(p);
  }
  static double fpp(double t, double p) {
    const double s = std::sin(t), c = std::cos(t);
    return -2 * s * s * std::sin(2 * p) - s * c * std::sin(p);
  }
};
}  // namespace

TEST_CASE("SH transform: round trip of band-limited fields at machine precision up to p = 64", "[sh]") {
  for (int p : {1, 2, 3, 8, 16, 32, 64}) {
    ShTransform tr(p);
    const ShCoeffs c = random_coeffs(p, 11u + p);
    const GridField f = tr.synthesize(c);
    const ShCoeffs c2 = tr.analyze(f);
    INFO("p = " << p);
    CHECK(max_diff(c, c2) < 1e-13 * std::sqrt(double(p + 1)) * c.c.cwiseAbs().maxCoeff());
    const GridField f2 = tr.synthesize(c2);
    CHECK((f - f2).abs().maxCoeff() < 1e-12 * f.abs().maxCoeff());
  }
}

TEST_CASE("SH transform: projection of a smooth field converges spectrally", "[sh]") {
  // f = exp(x + 0.5 y - 0.3 z) on the unit sphere is entire but not band-limited.
  auto f = [](double t, double p) {
    return std::exp(std::sin(t) * std::cos(p) + 0.5 * std::sin(t) * std::sin(p) - 0.3 * std::cos(t));
  };
  std::vector<double> ps, errs;
  for (int p = 2; p <= 20; p += 2) {
    ShTransform tr(p);
    const ShCoeffs c = tr.analyze(tr.grid().sample(f));
    double e = 0;
    for (double t : {0.1, 0.8, 1.7, 2.9})
      for (double ph : {0.0, 1.1, 4.0}) e = std::max(e, std::abs(evaluate(c, t, ph) - f(t, ph)));
    ps.push_back(p);
    errs.push_back(e);
  }
  INFO("errors: " << errs[0] << " ... " << errs.back());
  // entire function: the error falls faster than geometrically; at least a decade per order
  CHECK(bics::test::log10_slope(ps, errs, 1e-14) < -0.5);
  CHECK(bics::test::decays_geometrically(errs, 0.5, 1e-13));
  CHECK(errs.back() < 1e-13);
}

TEST_CASE("SH transform: spectral derivatives of a band-limited field are exact", "[sh]") {
  for (int p : {3, 8, 33}) {
    ShTransform tr(p);
    const ShCoeffs c = tr.analyze(tr.grid().sample(Analytic::f));
    const ShGrid& g = tr.grid();
    const std::pair<Deriv, double (*)(double, double)> cases[] = {
        {Deriv::None, Analytic::f},         {Deriv::Theta, Analytic::ft},     {Deriv::Phi, Analytic::fp},
        {Deriv::ThetaTheta, Analytic::ftt}, {Deriv::ThetaPhi, Analytic::ftp}, {Deriv::PhiPhi, Analytic::fpp}};
    const GridDerivatives all = tr.synthesize_derivatives(c);
    const GridField* fields[] = {&all.f, &all.f_t, &all.f_p, &all.f_tt, &all.f_tp, &all.f_pp};
    int k = 0;
    const int order[] = {0, 1, 1, 2, 2, 2};
    for (const auto& [d, exact] : cases) {
      // round-off in the coefficients is amplified by l per derivative
      const double tol = 1e-13 + 1e-14 * std::pow(p + 1.0, order[k]);
      const GridField num = tr.synthesize(c, d);
      INFO("p = " << p << ", derivative " << int(d) << ", error " << (num - g.sample(exact)).abs().maxCoeff());
      CHECK((num - g.sample(exact)).abs().maxCoeff() < tol);
      CHECK((*fields[k++] - num).abs().maxCoeff() < 1e-13);
    }
  }
}

TEST_CASE("SH evaluation at arbitrary points agrees with the grid and the function", "[sh]") {
  const int p = 12;
  ShTransform tr(p);
  const ShCoeffs c = random_coeffs(p, 5);
  const GridField f = tr.synthesize(c);
  CHECK(evaluate(c, tr.grid().theta(3), tr.grid().phi(7)) == Approx(f(3, 7)).margin(1e-12));
  const ShCoeffs a = tr.analyze(tr.grid().sample(Analytic::f));
  for (double t : {0.0, 1e-9, 0.4, 1.5707963, 3.14159265358979})
    for (double ph : {0.0, 2.5, 6.2}) CHECK(evaluate(a, t, ph) == Approx(Analytic::f(t, ph)).margin(1e-13));
}

TEST_CASE("SH resampling: zero-padding is exact, filtered downsampling removes the top modes", "[sh]") {
  const int p = 12, q = 24;
  const ShCoeffs c = random_coeffs(p, 7);
  const ShCoeffs up = resample(c, q);
  ShTransform tq(q);
  const GridField fq = tq.synthesize(up);
  CHECK(fq(5, 9) == Approx(evaluate(c, tq.grid().theta(5), tq.grid().phi(9))).margin(1e-12));
  CHECK(max_diff(resample(up, p), c) == 0.0);
  // analysis on the finer grid returns the same coefficients (anti-aliased products rely on this)
  CHECK(max_diff(tq.analyze(fq).resized(p), c) < 1e-13 * c.c.cwiseAbs().maxCoeff());
  // exponential filter sigma(l) = exp(-36 (l/q)^16): degree q damped to exp(-36) ~ 2e-16
  const ShCoeffs down = resample(c, 8, exponential_filter());
  REQUIRE(down.p == 8);
  for (int l : {0, 2, 6, 8})
    CHECK(std::abs(down(l, 0) - c(l, 0) * std::exp(-36 * std::pow(l / 8.0, 16))) < 1e-15 * std::abs(c(l, 0)));
  CHECK(std::abs(down(8, 3)) < 3e-16 * std::abs(c(8, 3)));
}

TEST_CASE("SH transform refuses coefficients above its order", "[sh]") {
  ShTransform tr(4);
  CHECK_THROWS_AS(tr.synthesize(random_coeffs(6, 1)), bics::Error);
  CHECK_THROWS_AS(ShGrid(0), bics::Error);
}
