#include "bics/sh/coeffs.hpp"

#include <algorithm>
#include <cmath>

#include "bics/util/error.hpp"

namespace bics::sh {

ShCoeffs::ShCoeffs(int order) : p(order), c(Eigen::VectorXcd::Zero(num_lm(order))) {
  require(order >= 0, "spherical-harmonic order must be non-negative");
}

ShCoeffs ShCoeffs::resized(int q) const {
  ShCoeffs out(q);
  const int n = std::min(p, q);
  for (int m = 0; m <= n; ++m)
    for (int l = m; l <= n; ++l) out(l, m) = (*this)(l, m);
  return out;
}

void ShCoeffs::filter(const std::function<double(int l)>& sigma) {
  for (int l = 0; l <= p; ++l) {
    const double s = sigma(l);
    for (int m = 0; m <= l; ++m) (*this)(l, m) *= s;
  }
}

double ShCoeffs::degree_norm(int l) const {
  double s = std::norm((*this)(l, 0));
  for (int m = 1; m <= l; ++m) s += 2.0 * std::norm((*this)(l, m));
  return std::sqrt(s);
}

double ShCoeffs::l2_norm() const {
  double s = 0.0;
  for (int l = 0; l <= p; ++l) s += std::pow(degree_norm(l), 2);
  return std::sqrt(s);
}

ShCoeffs resample(const ShCoeffs& f, int q, const std::function<double(int l, int q)>& sigma) {
  ShCoeffs out = f.resized(q);
  if (q < f.p && sigma) out.filter([&](int l) { return sigma(l, q); });
  return out;
}

ShVector resample(const ShVector& f, int q, const std::function<double(int l, int q)>& sigma) {
  return {resample(f[0], q, sigma), resample(f[1], q, sigma), resample(f[2], q, sigma)};
}

std::function<double(int l, int q)> exponential_filter(double alpha, int s) {
  return [alpha, s](int l, int q) { return q > 0 ? std::exp(-alpha * std::pow(double(l) / q, 2 * s)) : 1.0; };
}

}  // namespace bics::sh
