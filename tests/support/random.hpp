#pragma once
// Reproducible random inputs for tests.
#include <random>

#include "bics/sh/coeffs.hpp"

namespace bics::test {

/// Coefficients of order p with independent standard normal real and imaginary parts
/// (F_l0 real, as for any real field).
inline sh::ShCoeffs random_coeffs(int p, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> N;
  sh::ShCoeffs c(p);
  for (int m = 0; m <= p; ++m)
    for (int l = m; l <= p; ++l) c(l, m) = {N(gen), m == 0 ? 0.0 : N(gen)};
  return c;
}

}  // namespace bics::test
