#pragma once
// Fully normalized associated Legendre functions (no Condon-Shortley phase).
//
//   Pbar_lm(t) = sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!) P_l^m(t),  0 <= m <= l <= p,
//
// so that Y_lm(theta, phi) = Pbar_lm(cos theta) e^{i m phi} is orthonormal on the unit
// sphere and Y_{l,-m} = conj(Y_lm). Computed by the standard stable three-term recurrence
// in l started from the sectoral values Pbar_mm = sqrt((2m+1)/(2m)) sin(theta) Pbar_{m-1,m-1};
// no factorials are formed, so nothing overflows (tested to p = 128 on the Gauss grid).
// theta-derivatives come from the division-free identities
//   dPbar_l0/dtheta = -sqrt(l(l+1)) Pbar_l1,
//   dPbar_lm/dtheta = ( sqrt((l+m)(l-m+1)) Pbar_{l,m-1} - sqrt((l-m)(l+m+1)) Pbar_{l,m+1} )/2,
// which stay accurate next to the poles.
#include <vector>

namespace bics::sh {

/// Number of (l, m) pairs with 0 <= m <= l <= p.
constexpr int num_lm(int p) { return (p + 1) * (p + 2) / 2; }
/// Position of (l, m) in an m-major table of order p: all l for m = 0, then m = 1, ...
constexpr int lm_index(int p, int l, int m) { return m * (p + 1) - m * (m - 1) / 2 + (l - m); }

/// Values (and optionally first and second theta-derivatives) of Pbar_lm(cos theta) for
/// all 0 <= m <= l <= p, stored m-major (lm_index). Vectors are resized as needed.
void legendre_table(int p, double theta, std::vector<double>& value, std::vector<double>* dtheta = nullptr,
                    std::vector<double>* dtheta2 = nullptr);

}  // namespace bics::sh
