#include "liron_mochon.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace bics::kernels::lm {

namespace {
constexpr double pi = 3.14159265358979323846;

// (1 + u) e^(-u) - 1 without cancellation for small u
double gm(double u) {
  if (u > 1.0) return (1.0 + u) * std::exp(-u) - 1.0;
  // sum_{n>=2} (-1)^n (1 - n) u^n/n!
  double term = 1.0, sum = 0.0;  // term = (-u)^n/n!
  for (int n = 1; n < 40; ++n) {
    term *= -u / n;
    const double t = (1.0 - n) * term;
    sum += t;
    if (n > 2 && std::abs(t) < 1e-18 * std::abs(sum)) break;
  }
  return sum;
}

// sinh(z)/z and sum_{n>=1} 2n z^(2n-2)/(2n+1)!  (= (z cosh z - sinh z)/z^3)
double sinhc(double z) {
  if (std::abs(z) > 1e-3) return std::sinh(z) / z;
  return 1.0 + z * z / 6.0 + z * z * z * z / 120.0;
}
double f4(double z) {
  if (std::abs(z) > 0.5) return (z * std::cosh(z) - std::sinh(z)) / (z * z * z);
  double term = 1.0 / 6.0, sum = 0.0;  // term = z^(2n-2)/(2n+1)!
  for (int n = 1; n < 30; ++n) {
    const double t = 2.0 * n * term;
    sum += t;
    if (t < 1e-18 * sum) break;
    term *= z * z / ((2.0 * n + 2.0) * (2.0 * n + 3.0));
  }
  return sum;
}

// Basis functions of the wall-normal velocity with first and second derivatives and the pressure
// they carry, p^ = d/dx'(d^2/dx'^2 - k^2) w/k^2.
struct Basis {
  double v[4], d1[4], d2[4], pr[4];
};

// kH >= 1: phi1 = e^(-kx'), phi2 = kx' e^(-kx'), phi3 = e^(-k eta), phi4 = k eta e^(-k eta), eta = H - x'.
Basis exponential_basis(double k, double x, double H) {
  const double eta = H - x, e1 = std::exp(-k * x), e2 = std::exp(-k * eta);
  Basis b;
  b.v[0] = e1, b.d1[0] = -k * e1, b.d2[0] = k * k * e1, b.pr[0] = 0.0;
  b.v[1] = k * x * e1, b.d1[1] = k * (1.0 - k * x) * e1, b.d2[1] = k * k * (k * x - 2.0) * e1, b.pr[1] = 2.0 * k * e1;
  b.v[2] = e2, b.d1[2] = k * e2, b.d2[2] = k * k * e2, b.pr[2] = 0.0;
  b.v[3] = k * eta * e2, b.d1[3] = -k * (1.0 - k * eta) * e2, b.d2[3] = k * k * (k * eta - 2.0) * e2,
  b.pr[3] = -2.0 * k * e2;
  return b;
}

// kH < 1, xi = x' - H/2, z = k xi: b1 = cosh z, b2 = sinh(z)/k, b3 = xi sinh(z)/k,
// b4 = 3 (xi cosh z - sinh(z)/k)/k^2; they tend to 1, xi, xi^2, xi^3 as k -> 0.
Basis series_basis(double k, double x, double H) {
  const double xi = x - 0.5 * H, z = k * xi, ch = std::cosh(z), sh = std::sinh(z), shk = xi * sinhc(z);
  Basis b;
  b.v[0] = ch, b.d1[0] = k * sh, b.d2[0] = k * k * ch, b.pr[0] = 0.0;
  b.v[1] = shk, b.d1[1] = ch, b.d2[1] = k * sh, b.pr[1] = 0.0;
  b.v[2] = xi * shk, b.d1[2] = shk + xi * ch, b.d2[2] = 2.0 * ch + z * sh, b.pr[2] = 2.0 * shk;
  b.v[3] = 3.0 * xi * xi * xi * f4(z), b.d1[3] = 3.0 * xi * shk, b.d2[3] = 3.0 * (shk + xi * ch),
  b.pr[3] = 6.0 * ch / (k * k);
  return b;
}

// Series basis: solve for coefficients from wall data (values v0, v1 and slopes d0, d1 at x' = 0, H)
// by the even and odd parts, two well-conditioned 2x2 systems. vo_diff = v1 - v0 given separately
// so that it can be formed without cancellation.
void series_solve(double k, double H, double v0, double v1, double vo_diff, double d0, double d1, double c[4]) {
  const Basis b = series_basis(k, H, H);  // at xi = H/2
  const double ve = 0.5 * (v0 + v1), de = 0.5 * (d1 - d0), vo = 0.5 * vo_diff, dO = 0.5 * (d1 + d0);
  double det = b.v[0] * b.d1[2] - b.v[2] * b.d1[0];
  c[0] = (ve * b.d1[2] - b.v[2] * de) / det;
  c[2] = (b.v[0] * de - b.d1[0] * ve) / det;
  det = b.v[1] * b.d1[3] - b.v[3] * b.d1[1];
  c[1] = (vo * b.d1[3] - b.v[3] * dO) / det;
  c[3] = (b.v[1] * dO - b.d1[1] * vo) / det;
}

void exponential_solve(double k, double H, double v0, double v1, double d0, double d1, double c[4]) {
  const double e = std::exp(-k * H), kH = k * H;
  Eigen::Matrix4d M;
  // rows: value and slope/k at x' = 0, value and slope/k at x' = H
  M << 1.0, 0.0, e, kH * e,           //
      -1.0, 1.0, e, -(1.0 - kH) * e,  //
      e, kH * e, 1.0, 0.0,            //
      -e, (1.0 - kH) * e, 1.0, -1.0;
  const Eigen::Vector4d rhs(v0, d0 / k, v1, d1 / k);
  const Eigen::Vector4d sol = M.fullPivLu().solve(rhs);
  for (int i = 0; i < 4; ++i) c[i] = sol[i];
}
}  // namespace

Modes image_modes(double k, double xs, double H) {
  Modes m;
  m.k = k;
  m.series = k * H < 1.0;
  const double a = xs, b = H - xs, ea = std::exp(-k * a), eb = std::exp(-k * b);
  // Free Stokeslet at the walls (s = x' - xs: -a at x' = 0, +b at x' = H):
  //   F_n: w = 2 pi (1 + k|s|) e^(-k|s|)/k, w' = -2 pi k s e^(-k|s|)
  //   F_k: w~ = 2 pi s e^(-k|s|),          w~' = 2 pi (1 - k|s|) e^(-k|s|)
  // The image takes minus these values.
  const double dn0 = -2.0 * pi * k * a * ea, dn1 = 2.0 * pi * k * b * eb;  // -w'(0), -w'(H)
  if (m.series) {
    // the constant part -2 pi/k of the data in closed form: even solution with unit values and zero
    // slopes, alpha cosh z + beta xi sinh(z)/k
    const double S = std::sinh(0.5 * k * H), C = std::cosh(0.5 * k * H), den = std::sinh(k * H) + k * H;
    const double alpha = (2.0 * S + k * H * C) / den, beta = -2.0 * k * k * S / den;
    const double ga = gm(k * a), gb = gm(k * b);
    series_solve(k, H, -2.0 * pi * ga / k, -2.0 * pi * gb / k, -2.0 * pi * (gb - ga) / k, dn0, dn1, m.cn);
    m.cn[0] -= 2.0 * pi / k * alpha;
    m.cn[2] -= 2.0 * pi / k * beta;
    series_solve(k, H, 2.0 * pi * a * ea, -2.0 * pi * b * eb, -2.0 * pi * b * eb - 2.0 * pi * a * ea,
                 -2.0 * pi * (1.0 - k * a) * ea, -2.0 * pi * (1.0 - k * b) * eb, m.ck);
  } else {
    exponential_solve(k, H, -2.0 * pi * (1.0 + k * a) * ea / k, -2.0 * pi * (1.0 + k * b) * eb / k, dn0, dn1, m.cn);
    exponential_solve(k, H, 2.0 * pi * a * ea, -2.0 * pi * b * eb, -2.0 * pi * (1.0 - k * a) * ea,
                      -2.0 * pi * (1.0 - k * b) * eb, m.ck);
  }
  // transverse: u = 4 pi e^(-k|s|)/k free; image E e^(-kx') + F e^(-k(H-x'))
  const double den = -std::expm1(-2.0 * k * H);
  m.E = -4.0 * pi / k * ea * (-std::expm1(-2.0 * k * b)) / den;
  m.F = -4.0 * pi / k * eb * (-std::expm1(-2.0 * k * a)) / den;
  return m;
}

Values evaluate(const Modes& m, double xt, double H) {
  const double k = m.k;
  const Basis b = m.series ? series_basis(k, xt, H) : exponential_basis(k, xt, H);
  Values v{};
  for (int i = 0; i < 4; ++i) {
    v.Wn += m.cn[i] * b.v[i];
    v.DWn += m.cn[i] * b.d1[i];
    v.DUn += m.cn[i] * b.d2[i];
    v.Pn += m.cn[i] * b.pr[i];
    v.Wk += m.ck[i] * b.v[i];
    v.DWk += m.ck[i] * b.d1[i];
    v.DUk += m.ck[i] * b.d2[i];
    v.Pk += m.ck[i] * b.pr[i];
  }
  v.Un = v.DWn / k;
  v.Uk = v.DWk / k;
  v.DUn /= k;
  v.DUk /= k;
  const double e1 = std::exp(-k * xt), e2 = std::exp(-k * (H - xt));
  v.Tt = m.E * e1 + m.F * e2;
  v.DTt = k * (m.F * e2 - m.E * e1);
  return v;
}

Values lower_wall_image(double k, double xs, double xt) {
  const double ea = std::exp(-k * xs), e1 = std::exp(-k * xt);
  Values v{};
  {  // F_n: w = (A + B x') e^(-kx'), A = -2 pi (1 + k xs) e^(-k xs)/k, B = -2 pi (1 + 2 k xs) e^(-k xs)
    const double A = -2.0 * pi * (1.0 + k * xs) * ea / k, B = -2.0 * pi * (1.0 + 2.0 * k * xs) * ea;
    const double q = -2.0 * pi * k * xs * ea - k * B * xt;  // w' e^(kx')
    v.Wn = (A + B * xt) * e1;
    v.DWn = q * e1;
    v.Un = v.DWn / k;
    v.DUn = (-B - q) * e1;
    v.Pn = 2.0 * B * e1;
  }
  {  // F_k: A = 2 pi xs e^(-k xs), B = -2 pi (1 - 2 k xs) e^(-k xs)
    const double A = 2.0 * pi * xs * ea, B = -2.0 * pi * (1.0 - 2.0 * k * xs) * ea;
    const double q = -2.0 * pi * (1.0 - k * xs) * ea - k * B * xt;
    v.Wk = (A + B * xt) * e1;
    v.DWk = q * e1;
    v.Uk = v.DWk / k;
    v.DUk = (-B - q) * e1;
    v.Pk = 2.0 * B * e1;
  }
  const double E = -4.0 * pi / k * ea;
  v.Tt = E * e1;
  v.DTt = -k * E * e1;
  return v;
}

Bessel bessel(double x) {
  double J0, J1, J1x, J2, J2x;
  if (x < 0.5) {
    const double x2 = x * x;
    J0 = 1.0 - x2 / 4.0 * (1.0 - x2 / 16.0 * (1.0 - x2 / 36.0 * (1.0 - x2 / 64.0 * (1.0 - x2 / 100.0))));
    J1x = 0.5 * (1.0 - x2 / 8.0 * (1.0 - x2 / 24.0 * (1.0 - x2 / 48.0 * (1.0 - x2 / 80.0 * (1.0 - x2 / 120.0)))));
    J2x = x / 8.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 32.0 * (1.0 - x2 / 60.0 * (1.0 - x2 / 96.0 * (1.0 - x2 / 140.0)))));
    J1 = x * J1x;
    J2 = x * J2x;
  } else {
    J0 = ::j0(x);
    J1 = ::j1(x);
    J1x = J1 / x;
    J2 = 2.0 * J1x - J0;
    J2x = J2 / x;
  }
  return {J0, J1, J1x, J2, J2x};
}

Values wall_images(double k, double xs, double xt, double H) {
  Values v = lower_wall_image(k, xs, xt);
  // the upper wall's image by reflection x' -> H - x': normal components and d/dx' change sign
  const Values u = lower_wall_image(k, H - xs, H - xt);
  v.Wn += u.Wn, v.Un -= u.Un, v.Wk -= u.Wk, v.Uk += u.Uk, v.Tt += u.Tt, v.Pn -= u.Pn, v.Pk += u.Pk;
  v.DWn -= u.DWn, v.DUn += u.DUn, v.DWk += u.DWk, v.DUk -= u.DUk, v.DTt -= u.DTt;
  return v;
}

void subtract(Values& v, const Values& b) {
  v.Wn -= b.Wn, v.Un -= b.Un, v.Wk -= b.Wk, v.Uk -= b.Uk, v.Tt -= b.Tt, v.Pn -= b.Pn, v.Pk -= b.Pk;
  v.DWn -= b.DWn, v.DUn -= b.DUn, v.DWk -= b.DWk, v.DUk -= b.DUk, v.DTt -= b.DTt;
}

void integrands(double k, double rho, const Values& v, double out[17]) { integrands(k, bessel(k * rho), v, out); }

void integrands(double k, const Bessel& B, const Values& v, double out[17]) {
  const double J0 = B.J0, J1 = B.J1, J1x = B.J1x, J2 = B.J2, J2x = B.J2x;
  const double c = k / (2.0 * pi), c2 = c * k;
  out[0] = c * v.Wn * J0;
  out[1] = -c * v.Un * J1;
  out[2] = c * v.Wk * J1;
  out[3] = c * (v.Tt * (J0 - J1x) + v.Uk * J1x);
  out[4] = c * (v.Tt - v.Uk) * J2;
  out[5] = -c2 * v.Wn * J1;
  out[6] = -c2 * v.Un * (J0 - J1x);
  out[7] = c2 * v.Wk * (J0 - J1x);
  out[8] = c2 * (v.Tt * (J2x - J1) - v.Uk * J2x);
  out[9] = c2 * (v.Tt - v.Uk) * (J1 - 2.0 * J2x);
  out[10] = c * v.DWn * J0;
  out[11] = -c * v.DUn * J1;
  out[12] = c * v.DWk * J1;
  out[13] = c * (v.DTt * (J0 - J1x) + v.DUk * J1x);
  out[14] = c * (v.DTt - v.DUk) * J2;
  out[15] = c * v.Pn * J0;
  out[16] = c * v.Pk * J1;
}

}  // namespace bics::kernels::lm
