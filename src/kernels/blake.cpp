#include "bics/kernels/blake.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "bics/util/error.hpp"
#include "bics/util/log.hpp"
#include "bics/util/simd.hpp"

namespace bics::kernels {

namespace {

// Forward-mode derivative in three directions: value and gradient.
struct Dual {
  double v;
  Eigen::Vector3d g;
  Dual(double value = 0.0) : v(value), g(Eigen::Vector3d::Zero()) {}
  Dual(double value, const Eigen::Vector3d& grad) : v(value), g(grad) {}
};
inline Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.g + b.g}; }
inline Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.g - b.g}; }
inline Dual operator-(const Dual& a) { return {-a.v, -a.g}; }
inline Dual operator*(const Dual& a, const Dual& b) { return {a.v * b.v, a.g * b.v + a.v * b.g}; }
inline Dual operator/(const Dual& a, const Dual& b) { return {a.v / b.v, (a.g * b.v - a.v * b.g) / (b.v * b.v)}; }
inline Dual sqrt(const Dual& a) {
  const double s = std::sqrt(a.v);
  return {s, a.g / (2.0 * s)};
}
inline double value(double a) { return a; }
inline double value(const Dual& a) { return a.v; }
using std::sqrt;

// Blake's tensor G_ij (velocity i at x, force j at y) and pressure P_j (u = G F/(8 pi), p = P.F/(8 pi))
// in local coordinates (normal axis last, wall at height 0), for a target of scalar type T.
// Pressure of the image system: P_j = 2 r_j/r^3 - 2 R_j/R^3 - 4 h M_jk d/dR_k (R_3/R^3).
template <class T>
void blake_local(const std::array<T, 3>& xl, const Eigen::Vector3d& yl, bool regular, T G[3][3], T P[3]) {
  const double h = yl[2];
  T r[3], R[3];
  for (int a = 0; a < 3; ++a) {
    r[a] = xl[a] - T(yl[a]);
    R[a] = xl[a] - T(a == 2 ? -h : yl[a]);
  }
  const T Rn = sqrt(R[0] * R[0] + R[1] * R[1] + R[2] * R[2]);
  const T iR = T(1.0) / Rn, iR3 = iR * iR * iR, iR5 = iR3 * iR * iR;
  const T R3 = R[2];
  const double M[3] = {1.0, 1.0, -1.0};
  T ir = 0.0, ir3 = 0.0;
  if (!regular) {
    const T rn = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    ir = T(1.0) / rn;
    ir3 = ir * ir * ir;
  }
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      const double dik = i == k ? 1.0 : 0.0, di3 = i == 2 ? 1.0 : 0.0, d3k = k == 2 ? 1.0 : 0.0;
      T g = -(T(dik) * iR + R[i] * R[k] * iR3);
      if (!regular) g = g + T(dik) * ir + r[i] * r[k] * ir3;
      const T dA = T(h) * (T(dik) * iR3 - T(3.0) * R[i] * R[k] * iR5) + T(di3) * R[k] * iR3 -
                   (T(dik) * R3 + R[i] * T(d3k)) * iR3 + T(3.0) * R[i] * R3 * R[k] * iR5;
      G[i][k] = g + T(2.0 * h * M[k]) * dA;
    }
    // d/dR_k (R_3/R^3) = delta_3k/R^3 - 3 R_3 R_k/R^5, with j = k (M diagonal)
    const double d3i = i == 2 ? 1.0 : 0.0;
    T pj = -T(2.0) * R[i] * iR3 - T(4.0 * h * M[i]) * (T(d3i) * iR3 - T(3.0) * R3 * R[i] * iR5);
    if (!regular) pj = pj + T(2.0) * r[i] * ir3;
    P[i] = pj;
  }
}

// global (x normal) = Pm local
Eigen::Matrix3d local_to_global(int side) {
  Eigen::Matrix3d Pm = Eigen::Matrix3d::Zero();
  Pm(0, 2) = side;
  Pm(1, 0) = 1.0;
  Pm(2, 1) = 1.0;
  return Pm;
}
Eigen::Vector3d to_local(const Eigen::Vector3d& v, double wall_x, int side) {
  return {v[1], v[2], side * (v[0] - wall_x)};
}

}  // namespace

Eigen::Matrix3d blake_tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double wall_x, int side,
                             bool regular) {
  const Eigen::Vector3d xl = to_local(x, wall_x, side), yl = to_local(y, wall_x, side);
  double G[3][3], P[3];
  blake_local<double>({xl[0], xl[1], xl[2]}, yl, regular, G, P);
  Eigen::Matrix3d Gl;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Gl(i, j) = G[i][j];
  const Eigen::Matrix3d Pm = local_to_global(side);
  return Pm * Gl * Pm.transpose();
}

Eigen::Vector3d blake_pressure(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double wall_x, int side,
                               bool regular) {
  const Eigen::Vector3d xl = to_local(x, wall_x, side), yl = to_local(y, wall_x, side);
  double G[3][3], P[3];
  blake_local<double>({xl[0], xl[1], xl[2]}, yl, regular, G, P);
  return local_to_global(side) * Eigen::Vector3d(P[0], P[1], P[2]);
}

std::array<Eigen::Matrix3d, 3> blake_stress(const Eigen::Vector3d& y, const Eigen::Vector3d& x, double wall_x, int side,
                                            bool regular) {
  // flow at the point y of a unit force e_i at x: velocity G_ji(y, x), pressure P_i(y, x)/(8 pi);
  // stress (times 8 pi) T[i](j, k) = -delta_jk P_i + d G_ji/d y_k + d G_ki/d y_j
  const Eigen::Vector3d yl = to_local(y, wall_x, side), xl = to_local(x, wall_x, side);
  std::array<Dual, 3> yd = {Dual(yl[0], Eigen::Vector3d::UnitX()), Dual(yl[1], Eigen::Vector3d::UnitY()),
                            Dual(yl[2], Eigen::Vector3d::UnitZ())};
  Dual G[3][3], P[3];
  blake_local<Dual>(yd, xl, regular, G, P);
  const Eigen::Matrix3d Pm = local_to_global(side);
  std::array<Eigen::Matrix3d, 3> Tl;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) Tl[i](j, k) = (j == k ? -P[i].v : 0.0) + G[j][i].g[k] + G[k][i].g[j];
  // rotate all three indices to global axes
  std::array<Eigen::Matrix3d, 3> T;
  for (int a = 0; a < 3; ++a) {
    T[a].setZero();
    for (int i = 0; i < 3; ++i) T[a] += Pm(a, i) * (Pm * Tl[i] * Pm.transpose());
  }
  return T;
}

WallScalars blake_image_scalars(double rho, double xt, double xs, double wall_x, int side, bool derivatives) {
  if (!derivatives) {
    // blake_local's image part written out for a target (rho, 0, z) and a source at height h:
    // R = (rho, 0, z + h), the components the scalars need
    const double h = side * (xs - wall_x), R0 = rho, R3 = side * (xt - wall_x) + h;
    const double iR = 1.0 / std::sqrt(R0 * R0 + R3 * R3), iR3 = iR * iR * iR, iR5 = iR3 * iR * iR;
    const double hR0R3 = 3.0 * R0 * R3 * iR5;
    const double G00 =
        -(iR + R0 * R0 * iR3) + 2.0 * h * (h * iR3 - 3.0 * h * R0 * R0 * iR5 - R3 * iR3 + 3.0 * R0 * R0 * R3 * iR5);
    const double G11 = -iR + 2.0 * h * (h * iR3 - R3 * iR3);
    const double G22 =
        -(iR + R3 * R3 * iR3) - 2.0 * h * (h * iR3 - 3.0 * h * R3 * R3 * iR5 - R3 * iR3 + 3.0 * R3 * R3 * R3 * iR5);
    const double G02 = -R0 * R3 * iR3 - 2.0 * h * (-h * hR0R3 - R0 * iR3 + R3 * hR0R3);
    const double G20 = -R0 * R3 * iR3 + 2.0 * h * (-h * hR0R3 + R0 * iR3 + R3 * hR0R3);
    const double P0 = -2.0 * R0 * iR3 + 4.0 * h * hR0R3, P2 = -2.0 * R3 * iR3 + 4.0 * h * (iR3 - 3.0 * R3 * R3 * iR5);
    WallScalars w;
    w.g = {G22, side * G02, side * G20, G11, G00 - G11};
    w.p = {side * P2, P0};
    return w;
  }
  // local axes: (y, z, side (x - wall)); the target (xt, rho, 0) as a dual number in (rho, -, xt)
  std::array<Dual, 3> tl = {Dual(rho, Eigen::Vector3d::UnitX()), Dual(0.0),
                            Dual(side * (xt - wall_x), side * Eigen::Vector3d::UnitZ())};
  const Eigen::Vector3d sl(0.0, 0.0, side * (xs - wall_x));
  Dual G[3][3], P[3];
  blake_local<Dual>(tl, sl, true, G, P);
  const Dual g[5] = {G[2][2], side * G[0][2], side * G[2][0], G[1][1], G[0][0] - G[1][1]};
  WallScalars w;
  for (int i = 0; i < 5; ++i) {
    w.g[i] = g[i].v;
    w.g_rho[i] = g[i].g[0];
    w.g_x[i] = g[i].g[2];
  }
  w.p[0] = side * P[2].v;
  w.p[1] = P[0].v;
  return w;
}

BICS_PAIR_KERNEL void add_blake_image_stokeslets(const Points& x, const Points& y, const Points& q, Points& u,
                                                 const double* wall_x, const int* side, int walls) {
  // The header's image terms applied to q in local axes (tangential 1, 2; normal n = side (x - x_w)),
  // with v = M q = (q1, q2, -qn) and (v . grad) of the bracket written out:
  //   u_i = -q_i/R - R_i (R.q)/R^3 + 2h { h [v_i/R^3 - 3 R_i (v.R)/R^5] - (v_i R_n + R_i v_n)/R^3
  //                                       + 3 R_i R_n (v.R)/R^5 + delta_in (v.R)/R^3 }
  for (Eigen::Index t = 0; t < x.rows(); ++t) {
    double u0 = 0, u1 = 0, u2 = 0;
    const double xt0 = x(t, 0), xt1 = x(t, 1), xt2 = x(t, 2);
    for (int w = 0; w < walls; ++w) {
      const double sd = side[w], tn = sd * (xt0 - wall_x[w]);
      double a1 = 0, a2 = 0, an = 0;
#pragma omp simd reduction(+ : a1, a2, an)
      for (Eigen::Index s = 0; s < y.rows(); ++s) {
        const double h = sd * (y(s, 0) - wall_x[w]);
        const double R1 = xt1 - y(s, 1), R2 = xt2 - y(s, 2), Rn = tn + h;
        const double q1 = q(s, 1), q2 = q(s, 2), qn = sd * q(s, 0);
        const double iR = 1.0 / std::sqrt(R1 * R1 + R2 * R2 + Rn * Rn), iR3 = iR * iR * iR, iR5 = iR3 * iR * iR;
        const double Rq = R1 * q1 + R2 * q2 + Rn * qn, vR = R1 * q1 + R2 * q2 - Rn * qn;
        // common factors of the terms in R_i and in v_i
        const double cR = -Rq * iR3 + 2.0 * h * (-3.0 * h * vR * iR5 + qn * iR3 + 3.0 * Rn * vR * iR5);
        const double cv = 2.0 * h * (h * iR3 - Rn * iR3);
        a1 += -q1 * iR + cR * R1 + cv * q1;
        a2 += -q2 * iR + cR * R2 + cv * q2;
        an += -qn * iR + cR * Rn - cv * qn + 2.0 * h * vR * iR3;
      }
      u0 += sd * an, u1 += a1, u2 += a2;
    }
    u(t, 0) += u0, u(t, 1) += u1, u(t, 2) += u2;
  }
}

BlakeKernel::BlakeKernel(double wall_x, int side) : xw_(wall_x), side_(side) {
  require(side == 1 || side == -1, "one-wall kernel: the fluid side must be +1 (x > wall) or -1 (x < wall)");
}

std::string BlakeKernel::name() const {
  std::ostringstream s;
  s << "one wall at x = " << xw_ << " (fluid at x " << (side_ > 0 ? ">" : "<") << " " << xw_ << ")";
  return s.str();
}

namespace {
void blake_stokeslet_sum(const Points& x, const Points& y, const Points& q, Points& u, double xw, int side,
                         bool regular) {
  log::Scope scope(log::event("KernelOneWall"));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s)
      u.row(t) += (blake_tensor(x.row(t).transpose(), y.row(s).transpose(), xw, side, regular) * q.row(s).transpose())
                      .transpose();
}
void blake_stresslet_sum(const Points& x, const Points& y, const Points& n, const Points& m, Points& u, double xw,
                         int side, bool regular) {
  log::Scope scope(log::event("KernelOneWall"));
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index s = 0; s < y.rows(); ++s) {
      const auto T = blake_stress(y.row(s).transpose(), x.row(t).transpose(), xw, side, regular);
      for (int i = 0; i < 3; ++i) u(t, i) += m.row(s) * T[i] * n.row(s).transpose();
    }
}
}  // namespace

void BlakeKernel::stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  blake_stokeslet_sum(x, y, q, u, xw_, side_, false);
}
void BlakeKernel::regular_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  blake_stokeslet_sum(x, y, q, u, xw_, side_, true);
}
void BlakeKernel::stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const {
  blake_stresslet_sum(x, y, n, m, u, xw_, side_, false);
}
void BlakeKernel::regular_stresslet(const Points& x, const Points& y, const Points& n, const Points& m,
                                    Points& u) const {
  blake_stresslet_sum(x, y, n, m, u, xw_, side_, true);
}

}  // namespace bics::kernels
