#pragma once
// Spherical-harmonic coefficients of a real field, order p:
//   f(theta, phi) = sum_l [ F_l0 Y_l0 + 2 Re sum_{m=1}^{l} F_lm Y_lm ],
// Y_lm = Pbar_lm(cos theta) e^{i m phi} (see legendre.hpp); F_l0 is real. Only m >= 0 is
// stored (F_{l,-m} = conj(F_lm)), m-major as in lm_index.
#include <Eigen/Core>
#include <array>
#include <complex>
#include <functional>

#include "bics/sh/legendre.hpp"

namespace bics::sh {

struct ShCoeffs {
  int p = 0;
  Eigen::VectorXcd c;

  ShCoeffs() = default;
  /// Zero coefficients of order p.
  explicit ShCoeffs(int order);

  std::complex<double>& operator()(int l, int m) { return c[lm_index(p, l, m)]; }
  const std::complex<double>& operator()(int l, int m) const { return c[lm_index(p, l, m)]; }

  /// The same field at order q: zero-padded (q > p) or truncated (q < p).
  ShCoeffs resized(int q) const;
  /// Multiplies F_lm by sigma(l) (a spectral filter).
  void filter(const std::function<double(int l)>& sigma);
  /// L2 norm of the field on the unit sphere (Parseval).
  double l2_norm() const;
  /// Norm sqrt(sum_m |F_lm|^2 with both signs of m) of degree l: the energy spectrum.
  double degree_norm(int l) const;
};

/// Coefficients of the three Cartesian components of a vector field (e.g. a surface).
using ShVector = std::array<ShCoeffs, 3>;

/// Resamples to order q. Downsampling (q < p) multiplies by the filter sigma(l, q) if
/// one is given, then truncates; upsampling zero-pads (exact).
ShCoeffs resample(const ShCoeffs& f, int q, const std::function<double(int l, int q)>& sigma = {});
ShVector resample(const ShVector& f, int q, const std::function<double(int l, int q)>& sigma = {});

/// Exponential filter sigma(l) = exp(-alpha (l/q)^(2s)): ~1 for low l, exp(-alpha) (round-off)
/// at l = q. alpha = 36 (machine epsilon), s = 8 by default.
std::function<double(int l, int q)> exponential_filter(double alpha = 36.0, int s = 8);

}  // namespace bics::sh
