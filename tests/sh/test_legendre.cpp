#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "bics/sh/grid.hpp"
#include "bics/sh/legendre.hpp"

using namespace bics::sh;
constexpr double pi = std::numbers::pi;

TEST_CASE("Legendre: closed forms of low degree, no Condon-Shortley phase", "[sh]") {
  const double th = 0.7, c = std::cos(th), s = std::sin(th);
  std::vector<double> P;
  legendre_table(3, th, P);
  CHECK(P[lm_index(3, 0, 0)] == Approx(1.0 / std::sqrt(4 * pi)).epsilon(1e-15));
  CHECK(P[lm_index(3, 1, 0)] == Approx(std::sqrt(3 / (4 * pi)) * c).epsilon(1e-14));
  CHECK(P[lm_index(3, 1, 1)] == Approx(std::sqrt(3 / (8 * pi)) * s).epsilon(1e-14));
  CHECK(P[lm_index(3, 2, 0)] == Approx(std::sqrt(5 / (16 * pi)) * (3 * c * c - 1)).epsilon(1e-14));
  CHECK(P[lm_index(3, 2, 2)] == Approx(std::sqrt(15 / (32 * pi)) * s * s).epsilon(1e-14));
  CHECK(P[lm_index(3, 3, 3)] == Approx(std::sqrt(35 / (64 * pi)) * s * s * s).epsilon(1e-14));
}

TEST_CASE("Legendre: orthonormal on the Gauss grid and finite up to p = 128", "[sh]") {
  for (int p : {16, 64, 128}) {
    ShGrid g(p);
    std::vector<std::vector<double>> tab(g.nlat());
    for (int i = 0; i < g.nlat(); ++i) legendre_table(p, g.theta(i), tab[i]);
    double worst = 0.0;
    bool finite = true;
    for (int m = 0; m <= p; m += (p > 32 ? 7 : 1))
      for (int l = m; l <= p; ++l)
        for (int l2 = m; l2 <= p; l2 += (p > 32 ? 5 : 1)) {
          double s = 0.0;
          for (int i = 0; i < g.nlat(); ++i) {
            const double a = tab[i][lm_index(p, l, m)], b = tab[i][lm_index(p, l2, m)];
            finite = finite && std::isfinite(a) && std::isfinite(b);
            s += 2 * pi * g.gauss_weight(i) * a * b;
          }
          worst = std::max(worst, std::abs(s - (l == l2 ? 1.0 : 0.0)));
        }
    INFO("p = " << p);
    CHECK(finite);
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("Legendre: theta-derivatives match finite differences", "[sh]") {
  const int p = 24;
  const double h = 1e-5;
  for (double th : {0.03, 0.9, 2.0, 3.1}) {
    std::vector<double> v, d1, d2, vp, vm, d1p, d1m;
    legendre_table(p, th, v, &d1, &d2);
    legendre_table(p, th + h, vp, &d1p);
    legendre_table(p, th - h, vm, &d1m);
    double e1 = 0, e2 = 0, scale = 0;
    for (int j = 0; j < num_lm(p); ++j) {
      e1 = std::max(e1, std::abs(d1[j] - (vp[j] - vm[j]) / (2 * h)));
      e2 = std::max(e2, std::abs(d2[j] - (d1p[j] - d1m[j]) / (2 * h)));
      scale = std::max(scale, std::abs(d2[j]));
    }
    INFO("theta = " << th);
    CHECK(e1 < 1e-6 * scale);  // central differences: O(h^2 p^3) truncation
    CHECK(e2 < 1e-6 * scale);
  }
}

TEST_CASE("Gauss-Legendre rule integrates polynomials of degree 2n-1 exactly", "[sh]") {
  for (int n : {1, 2, 5, 33, 129}) {
    std::vector<double> x, w;
    gauss_legendre(n, x, w);
    for (int d = 0; d <= 2 * n - 1; d += (n > 10 ? 13 : 1)) {
      double s = 0;
      for (int i = 0; i < n; ++i) s += w[i] * std::pow(x[i], d);
      const double exact = (d % 2 == 0) ? 2.0 / (d + 1) : 0.0;
      INFO("n = " << n << ", degree " << d);
      CHECK(s == Approx(exact).margin(1e-14));
    }
  }
}
