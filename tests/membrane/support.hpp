#pragma once
// Shapes shared by the membrane tests: a reference shape, a smoothly deformed current shape and
// a smooth virtual displacement, all at order p.
#include <cmath>
#include <random>

#include "bics/sh/transform.hpp"
#include "bics/surface/shapes.hpp"

namespace bics::test {

using surface::shapes::smoothly_deformed;

/// A random virtual displacement of degree <= lmax (stored at order p), amplitude ~ 1.
inline sh::ShVector smooth_direction(int p, int lmax, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> N;
  sh::ShVector v{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
  for (auto& c : v)
    for (int m = 0; m <= lmax; ++m)
      for (int l = m; l <= lmax; ++l) c(l, m) = {N(gen) / (1.0 + l), m == 0 ? 0.0 : N(gen) / (1.0 + l)};
  return v;
}

inline sh::ShVector axpy(const sh::ShVector& x, double e, const sh::ShVector& v) {
  sh::ShVector y = x;
  for (int c = 0; c < 3; ++c) y[c].c += e * v[c].c;
  return y;
}

}  // namespace bics::test
