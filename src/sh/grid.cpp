#include "bics/sh/grid.hpp"

#include <cmath>
#include <numbers>

#include "bics/util/error.hpp"

namespace bics::sh {

void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  require(n >= 1, "gauss_legendre: the number of nodes must be at least 1");
  nodes.assign(n, 0.0);
  weights.assign(n, 0.0);
  const double pi = std::numbers::pi;
  // P_n(x) and P_n'(x) by the three-term recurrence
  auto legendre = [n](double x, double& dp) {
    double p0 = 1.0, p1 = x;
    for (int k = 2; k <= n; ++k) {
      const double pk = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
      p0 = p1;
      p1 = pk;
    }
    if (n == 1) p0 = 1.0;
    dp = n * (x * p1 - p0) / (x * x - 1.0);
    return p1;
  };
  for (int j = 0; j < (n + 1) / 2; ++j) {
    // Tricomi's initial guess for the j-th largest root, then Newton.
    double x = std::cos(pi * (j + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      const double dx = legendre(x, dp) / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    legendre(x, dp);  // the derivative at the converged root
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    nodes[n - 1 - j] = x;
    nodes[j] = -x;
    weights[n - 1 - j] = w;
    weights[j] = w;
  }
  if (n % 2 == 1) nodes[n / 2] = 0.0;
}

ShGrid::ShGrid(int p) : p_(p) {
  require(p >= 1, "spherical-harmonic order p must be at least 1 (got " + std::to_string(p) + ")");
  std::vector<double> t, w;
  gauss_legendre(p + 1, t, w);
  const int n = p + 1;
  theta_.resize(n);
  cost_.resize(n);
  sint_.resize(n);
  gw_.resize(n);
  for (int i = 0; i < n; ++i) {  // theta increasing = t decreasing
    const double ti = t[n - 1 - i];
    cost_[i] = ti;
    sint_[i] = std::sqrt((1.0 - ti) * (1.0 + ti));
    theta_[i] = std::acos(ti);
    gw_[i] = w[n - 1 - i];
  }
  w_.resize(nlat(), nlon());
  const double dphi = 2.0 * std::numbers::pi / nlon();
  for (int i = 0; i < nlat(); ++i) w_.row(i).setConstant(gw_[i] * dphi);
}

double ShGrid::phi(int k) const { return 2.0 * std::numbers::pi * k / nlon(); }

}  // namespace bics::sh
