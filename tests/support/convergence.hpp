#pragma once
// Helpers for convergence tests: a test asserts a rate, not one tolerance at one resolution.
#include <algorithm>
#include <cmath>
#include <vector>

namespace bics::test {

/// Least-squares slope of log10(error) against the resolution, over the points whose error lies
/// above floor (round-off plateau excluded). Spectral convergence: slope < 0, roughly constant.
inline double log10_slope(const std::vector<double>& res, const std::vector<double>& err, double floor) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < res.size(); ++i) {
    if (!(err[i] > floor)) continue;
    const double x = res[i], y = std::log10(err[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++n;
  }
  if (n < 2) return -1e300;  // everything at round-off already
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/// True when each error is below `factor` times the previous one, until both reach floor.
inline bool decays_geometrically(const std::vector<double>& err, double factor, double floor) {
  for (std::size_t i = 1; i < err.size(); ++i) {
    if (err[i - 1] <= floor && err[i] <= floor) continue;
    if (!(err[i] < factor * err[i - 1]) && !(err[i] <= floor)) return false;
  }
  return true;
}

}  // namespace bics::test
