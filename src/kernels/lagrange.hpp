#pragma once
// Local Lagrange interpolation on uniform grids (the tabulated kernels).
#include <algorithm>
#include <cmath>

namespace bics::kernels {

constexpr int kMaxSten = 10;

/// Lagrange weights w and their derivatives dw for the stencil start..start+sten-1 on a uniform
/// grid (unit spacing, point t measured in grid units from node 0).
inline void lagrange(double t, int start, int sten, double* w, double* dw) {
  double x[kMaxSten];
  for (int i = 0; i < sten; ++i) x[i] = t - (start + i);
  for (int i = 0; i < sten; ++i) {
    double num = 1.0, den = 1.0, dnum = 0.0;
    for (int j = 0; j < sten; ++j) {
      if (j == i) continue;
      den *= double(i - j);
      dnum = dnum * x[j] + num;
      num *= x[j];
    }
    w[i] = num / den;
    dw[i] = dnum / den;
  }
}

/// First node of the stencil of sten nodes centred on t, kept inside [0, n).
inline int stencil_start(double t, int n, int sten) {
  const int s = int(std::floor(t)) - (sten - 1) / 2;
  return std::clamp(s, 0, n - sten);
}

}  // namespace bics::kernels
