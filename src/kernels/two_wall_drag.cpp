// The mid-plane drag of a rigid sphere between two walls through (a/l)^5 (two_wall.hpp).
#include <cmath>
#include <vector>

#include "bics/kernels/two_wall.hpp"
#include "bics/sh/grid.hpp"
#include "bics/util/error.hpp"

namespace bics::kernels {

double midplane_drag_expansion(const TwoWallKernel& G, double a) {
  require(a > 0.0 && a < 0.5 * G.gap(), "midplane_drag_expansion: the sphere radius must lie in (0, W/2) (got a = " +
                                            std::to_string(a) + ", W = " + std::to_string(G.gap()) + ")");
  // Gauss-Legendre in cos(theta) times a uniform rule in phi, exact for spherical harmonics of
  // degree <= 7 on each sphere; the higher harmonics of G'_zz on the sphere fall off like (a/l)^8:
  // n = 6 changes 1/f by 3e-7 relative at a/l = 0.4, far below the (a/l)^6 remainder.
  const int n = 4;
  std::vector<double> t, w;
  sh::gauss_legendre(n, t, w);
  std::vector<Eigen::Vector3d> pts;
  std::vector<double> wt;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      const double phi = M_PI * j / n, st = std::sqrt(1.0 - t[i] * t[i]);
      pts.emplace_back(a * st * std::cos(phi), a * st * std::sin(phi), a * t[i]);
      wt.push_back(w[i] / (4.0 * n));
    }
  double mean = 0.0;  // G'_zz(x, y) = G'_zz(y, x): each unordered pair once
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i; j < pts.size(); ++j)
      mean += (i == j ? 1.0 : 2.0) * wt[i] * wt[j] * G.tensor(pts[i], pts[j], true)(2, 2);
  return 1.0 / (1.0 + 0.75 * a * mean);
}

}  // namespace bics::kernels
