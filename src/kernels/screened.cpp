#include "bics/kernels/screened.hpp"

#include <Eigen/LU>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "bics/util/simd.hpp"

namespace bics::kernels {

namespace {
// c1chi * sqrt(pi) = sum_k a_k u^(2k)
constexpr double k_c1chi[] = {2,
                              -0.66666666666666663,
                              0.20000000000000001,
                              -0.047619047619047616,
                              0.0092592592592592587,
                              -0.0015151515151515152,
                              0.00021367521367521368,
                              -2.6455026455026456e-05,
                              2.9178338001867412e-06,
                              -2.9007704446300937e-07,
                              2.6245065927605612e-08,
                              -2.1784442074297146e-09,
                              1.6701405590294479e-10,
                              -1.1895588027275271e-11,
                              7.9108590329170514e-13};
// c2chi * sqrt(pi) = sum_k a_k u^(2k)
constexpr double k_c2chi[] = {-1.3333333333333333,     0.80000000000000004,     -0.2857142857142857,
                              0.07407407407407407,     -0.015151515151515152,   0.0025641025641025641,
                              -0.00037037037037037035, 4.6685340802987859e-05,  -5.221386800334169e-06,
                              5.2490131855211223e-07,  -4.7925772563453723e-08, 4.0083373416706753e-09,
                              -3.0928528870915703e-10, 2.2150405292167744e-11,  -1.4800962061586742e-12};
// c3chi * sqrt(pi) = sum_k a_k u^(2k)
constexpr double k_c3chi[] = {1.6000000000000001,      -1.1428571428571428,     0.44444444444444442,
                              -0.12121212121212122,    0.02564102564102564,     -0.0044444444444444444,
                              0.00065359477124183002,  -8.3542188805346704e-05, 9.4482237339380196e-06,
                              -9.5851545126907447e-07, 8.8183421516754851e-08,  -7.4228469290197687e-09,
                              5.7591053759636137e-10,  -4.1442693772442877e-11, 2.7807868115708424e-12};
// psi * sqrt(pi) = sum_k a_k u^(2k)
constexpr double k_psi[] = {6,
                            -3.3333333333333335,
                            1.3999999999999999,
                            -0.42857142857142855,
                            0.10185185185185185,
                            -0.019696969696969695,
                            0.003205128205128205,
                            -0.00044973544973544972,
                            5.5438842203548085e-05,
                            -6.0916179337231967e-06,
                            6.0363651633492904e-07,
                            -5.4461105185742868e-08,
                            4.5093795093795096e-09,
                            -3.4497205279098285e-10,
                            2.4523663002042859e-11};
// c1psi * sqrt(pi) = sum_k a_k u^(2k)
constexpr double k_c1psi[] = {-6.666666666666667,      5.5999999999999996,     -2.5714285714285716,
                              0.81481481481481477,     -0.19696969696969696,   0.038461538461538464,
                              -0.0062962962962962964,  0.00088702147525676937, -0.00010964912280701755,
                              1.2072730326698581e-05,  -1.198144314086343e-06, 1.0822510822510823e-07,
                              -8.9692733725655543e-09, 6.8666256405720005e-10, -4.8843174803236247e-11};
// c2psi * sqrt(pi) = sum_k a_k u^(2k)
constexpr double k_c2psi[] = {11.199999999999999,     -10.285714285714286,     4.8888888888888893,
                              -1.5757575757575757,    0.38461538461538464,     -0.075555555555555556,
                              0.01241830065359477,    -0.0017543859649122807,  0.00021730914588057444,
                              -2.396288628172686e-05, 2.3809523809523808e-06,  -2.1526256094157329e-07,
                              1.7853226665487201e-08, -1.3676088944906149e-09, 9.7327538404979487e-11};

double series(const double* a, int n, double u2) {
  double s = 0.0;
  for (int k = n - 1; k >= 0; --k) s = s * u2 + a[k];
  return s;
}
constexpr int kTerms = 15;
}  // namespace

ScreenedRadial hasimoto_radial(double r, double xi) {
  const double u = xi * r, x3 = xi * xi * xi, x5 = x3 * xi * xi, isp = 1.0 / std::sqrt(M_PI);
  ScreenedRadial c;
  if (u < 0.5) {  // the closed forms cancel to O(1) from terms of O(u^-5)
    const double u2 = u * u;
    c.c1chi = xi * isp * series(k_c1chi, kTerms, u2);
    c.c2chi = x3 * isp * series(k_c2chi, kTerms, u2);
    c.c3chi = x5 * isp * series(k_c3chi, kTerms, u2);
    c.psi = xi * isp * series(k_psi, kTerms, u2);
    c.c1psi = x3 * isp * series(k_c1psi, kTerms, u2);
    c.c2psi = x5 * isp * series(k_c2psi, kTerms, u2);
    return c;
  }
  const double E = std::exp(-u * u) * isp, F = std::erf(u);
  const double iu = 1.0 / u, iu2 = iu * iu, iu3 = iu2 * iu, iu4 = iu2 * iu2, iu5 = iu4 * iu;
  c.c1chi = xi * F * iu;
  c.c2chi = x3 * (2.0 * E * iu2 - F * iu3);
  c.c3chi = x5 * (-4.0 * E * iu2 - 6.0 * E * iu4 + 3.0 * F * iu5);
  c.psi = xi * (2.0 * E + 2.0 * F * iu);
  c.c1psi = x3 * (-4.0 * E + 4.0 * E * iu2 - 2.0 * F * iu3);
  c.c2psi = x5 * (8.0 * E - 8.0 * E * iu2 - 12.0 * E * iu4 + 6.0 * F * iu5);
  return c;
}

Eigen::Matrix3d stokeslet_far(const Eigen::Vector3d& r, double xi) {
  const ScreenedRadial c = hasimoto_radial(r.norm(), xi);
  return (c.psi - c.c1chi) * Eigen::Matrix3d::Identity() - c.c2chi * r * r.transpose();
}

Eigen::Matrix3d blake_image_far(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double wall_x, int side,
                                double xi) {
  // local axes as in blake.cpp: lateral (y, z), then the normal into the fluid; wall at height 0
  const Eigen::Vector3d xl(x[1], x[2], side * (x[0] - wall_x)), yl(y[1], y[2], side * (y[0] - wall_x));
  const double h = yl[2];
  const Eigen::Vector3d R(xl[0] - yl[0], xl[1] - yl[1], xl[2] + h);
  const ScreenedRadial c = hasimoto_radial(R.norm(), xi);
  const double M[3] = {1.0, 1.0, -1.0};
  // image = -S^F(R) + 2 h M_k d_k [ -(h/2) d_i psi - S^F_i3 ], the far part of Blake's
  // 2 h M_k d/dR_k [h R_i/R^3 - delta_i3/R - R_i R_3/R^3] with R_i/R^3 = -d_i (lap|R|)/2
  Eigen::Matrix3d Gl;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      const double dik = i == k ? 1.0 : 0.0, di3 = i == 2 ? 1.0 : 0.0, dk3 = k == 2 ? 1.0 : 0.0;
      const double S = dik * (c.psi - c.c1chi) - c.c2chi * R[i] * R[k];
      const double dA = -0.5 * h * (c.c1psi * dik + c.c2psi * R[k] * R[i]) - di3 * c.c1psi * R[k] +
                        c.c2chi * (dik * R[2] + dk3 * R[i] + di3 * R[k]) + c.c3chi * R[k] * R[i] * R[2];
      Gl(i, k) = -S + 2.0 * h * M[k] * dA;
    }
  // back to global axes (x normal): global = Pm local
  Eigen::Matrix3d Pm = Eigen::Matrix3d::Zero();
  Pm(0, 2) = side, Pm(1, 0) = 1.0, Pm(2, 1) = 1.0;
  return Pm * Gl * Pm.transpose();
}

namespace {
// The five combinations the pair sums need, at xi = 1 as functions of u: psi - c1chi, c2chi,
// c3chi, c1psi, c2psi; per interval of width 1/16 on [0, 6) the polynomial of degree 7 in t in
// [-1, 1] through the Chebyshev points (1e-13 of each), its coefficients by degree in eight lanes
// (the last three zero), so that one Horner step evaluates all five at once.
constexpr int kLanes = 8, kLaneDeg = 7, kLaneIntervals = 96;
constexpr double kLaneWidth = 1.0 / 16, kLaneUmax = kLaneIntervals * kLaneWidth;
struct LaneTable {
  alignas(64) double c[kLaneIntervals][kLaneDeg + 1][kLanes];
  LaneTable() {
    Eigen::Matrix<double, kLaneDeg + 1, kLaneDeg + 1> V;
    double t[kLaneDeg + 1];
    for (int a = 0; a <= kLaneDeg; ++a) {
      t[a] = std::cos(M_PI * (2 * a + 1) / (2.0 * (kLaneDeg + 1)));
      for (int b = 0; b <= kLaneDeg; ++b) V(a, b) = std::pow(t[a], b);
    }
    const auto lu = V.fullPivLu();
    for (int i = 0; i < kLaneIntervals; ++i) {
      Eigen::Matrix<double, kLaneDeg + 1, 5> f;
      for (int a = 0; a <= kLaneDeg; ++a) {
        const ScreenedRadial v = hasimoto_radial((i + 0.5 + 0.5 * t[a]) * kLaneWidth, 1.0);
        f.row(a) << v.psi - v.c1chi, v.c2chi, v.c3chi, v.c1psi, v.c2psi;
      }
      const Eigen::Matrix<double, kLaneDeg + 1, 5> co = lu.solve(f);
      for (int b = 0; b <= kLaneDeg; ++b)
        for (int l = 0; l < kLanes; ++l) c[i][b][l] = l < 5 ? co(b, l) : 0.0;
    }
  }
};

// The first `lanes` combinations at distance r (scaled by xi, xi^3, xi^5, xi^3, xi^5): Horner's
// rule on a vector of two lanes (the Stokeslet's two) or of all eight; beyond the table the
// unscreened values 1/r, -1/r^3, 3/r^5, -2/r^3, 6/r^5.
typedef double Lanes2 __attribute__((vector_size(16)));
typedef double Lanes8 __attribute__((vector_size(64)));
template <int lanes>
inline void lane_radial(const LaneTable& T, double r, double xi, const double* scale, double* out) {
  const double u = xi * r;
  if (u >= kLaneUmax) {
    const double ir = 1.0 / r, ir3 = ir * ir * ir, ir5 = ir3 * ir * ir;
    const double v[5] = {ir, -ir3, 3.0 * ir5, -2.0 * ir3, 6.0 * ir5};
    for (int l = 0; l < lanes; ++l) out[l] = v[l];
    return;
  }
  const int i = int(u * (1.0 / kLaneWidth));
  const double t = 2.0 * (u * (1.0 / kLaneWidth) - i) - 1.0;
  const double(*a)[kLanes] = T.c[i];
  using V = std::conditional_t<(lanes <= 2), Lanes2, Lanes8>;
  V s, c;
  std::memcpy(&s, a[kLaneDeg], sizeof(V));
  for (int b = kLaneDeg - 1; b >= 0; --b) {
    std::memcpy(&c, a[b], sizeof(V));
    s = s * t + c;
  }
  for (int l = 0; l < lanes; ++l) out[l] = s[l] * scale[l];
}
}  // namespace

BICS_PAIR_KERNEL void add_two_wall_far(const double x[3], const double* const y[3], const double* const q[3],
                                       std::size_t n, double W, double xi, double u[3]) {
  static const LaneTable table;
  const double x3 = xi * xi * xi, x5 = x3 * xi * xi;
  const double scale[kLanes] = {xi, x3, x5, x3, x5, 0.0, 0.0, 0.0};
  double u0 = 0.0, u1 = 0.0, u2 = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double y0 = y[0][j], q0 = q[0][j], q1 = q[1][j], q2 = q[2][j];
    const double r1 = x[1] - y[1][j], r2 = x[2] - y[2][j], r0 = x[0] - y0, rho2 = r1 * r1 + r2 * r2;
    double c[5];
    // the screened Stokeslet: (psi - c1chi) q - c2chi (r.q) r
    lane_radial<2>(table, std::sqrt(r0 * r0 + rho2), xi, scale, c);
    const double rq = r0 * q0 + r1 * q1 + r2 * q2;
    u0 += c[0] * q0 - c[1] * rq * r0, u1 += c[0] * q1 - c[1] * rq * r1, u2 += c[0] * q2 - c[1] * rq * r2;
    // each wall's screened image, from the mirror point (wall at -side W/2, source height h):
    // -S^F(R) q + 2 h [-(h/2)(c1psi qm + c2psi R (R.qm)) - nh c1psi (R.qm)
    //                  + c2chi (qm R_n + qm_n R + nh (R.qm)) + c3chi R R_n (R.qm)], qm = (-q0, q1, q2)
    for (int side = 1; side >= -1; side -= 2) {
      const double h = side * y0 + 0.5 * W, R0 = x[0] + y0 + side * W;
      lane_radial<5>(table, std::sqrt(R0 * R0 + rho2), xi, scale, c);
      const double Rqm = -R0 * q0 + r1 * q1 + r2 * q2, Rq = R0 * q0 + r1 * q1 + r2 * q2, Rn = side * R0;
      const double a = -0.5 * h * c[3] + c[1] * Rn;                                 // multiplies qm
      const double b = -0.5 * h * c[4] * Rqm - side * c[1] * q0 + c[2] * Rn * Rqm;  // multiplies R
      const double t0 = -a * q0 + b * R0 + side * (c[1] - c[3]) * Rqm;
      u0 += -(c[0] * q0 - c[1] * Rq * R0) + 2.0 * h * t0;
      u1 += -(c[0] * q1 - c[1] * Rq * r1) + 2.0 * h * (a * q1 + b * r1);
      u2 += -(c[0] * q2 - c[1] * Rq * r2) + 2.0 * h * (a * q2 + b * r2);
    }
  }
  u[0] += u0, u[1] += u1, u[2] += u2;
}

}  // namespace bics::kernels
