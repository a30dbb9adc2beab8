#include "bics/sh/legendre.hpp"

#include <cmath>
#include <numbers>

namespace bics::sh {

namespace {

// d/dtheta of an m-major table f_lm that transforms like Pbar_lm (see the header).
void dtheta_table(int p, const std::vector<double>& f, std::vector<double>& df) {
  df.assign(f.size(), 0.0);
  for (int m = 0; m <= p; ++m) {
    for (int l = m; l <= p; ++l) {
      const double up = (m + 1 <= l) ? f[lm_index(p, l, m + 1)] : 0.0;
      const double a = std::sqrt(double(l - m) * double(l + m + 1));
      if (m == 0) {
        df[lm_index(p, l, 0)] = -a * up;
      } else {
        const double down = f[lm_index(p, l, m - 1)];
        const double b = std::sqrt(double(l + m) * double(l - m + 1));
        df[lm_index(p, l, m)] = 0.5 * (b * down - a * up);
      }
    }
  }
}

}  // namespace

void legendre_table(int p, double theta, std::vector<double>& value, std::vector<double>* dtheta,
                    std::vector<double>* dtheta2) {
  value.assign(num_lm(p), 0.0);
  const double t = std::cos(theta);
  const double s = std::sin(theta);
  double pmm = 1.0 / std::sqrt(4.0 * std::numbers::pi);  // Pbar_00
  for (int m = 0; m <= p; ++m) {
    if (m > 0) pmm *= std::sqrt((2.0 * m + 1.0) / (2.0 * m)) * s;
    value[lm_index(p, m, m)] = pmm;
    if (m == p) break;
    double pl2 = pmm;                                 // Pbar_{l-2,m}
    double pl1 = std::sqrt(2.0 * m + 3.0) * t * pmm;  // Pbar_{m+1,m}
    value[lm_index(p, m + 1, m)] = pl1;
    for (int l = m + 2; l <= p; ++l) {
      const double l2 = double(l) * l, m2 = double(m) * m;
      const double a = std::sqrt((4.0 * l2 - 1.0) / (l2 - m2));
      const double b = std::sqrt((double(l - 1) * (l - 1) - m2) / (4.0 * double(l - 1) * (l - 1) - 1.0));
      const double pl = a * (t * pl1 - b * pl2);
      value[lm_index(p, l, m)] = pl;
      pl2 = pl1;
      pl1 = pl;
    }
  }
  if (dtheta || dtheta2) {
    std::vector<double> d1;
    dtheta_table(p, value, d1);
    if (dtheta2) dtheta_table(p, d1, *dtheta2);
    if (dtheta) *dtheta = std::move(d1);
  }
}

}  // namespace bics::sh
