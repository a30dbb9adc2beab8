#include "bics/kernels/wall_scalars.hpp"

#include <cmath>

namespace bics::kernels {

WallScalars& WallScalars::operator+=(const WallScalars& o) {
  for (int i = 0; i < 5; ++i) g[i] += o.g[i], g_rho[i] += o.g_rho[i], g_x[i] += o.g_x[i];
  for (int i = 0; i < 2; ++i) p[i] += o.p[i];
  return *this;
}
WallScalars& WallScalars::operator-=(const WallScalars& o) {
  for (int i = 0; i < 5; ++i) g[i] -= o.g[i], g_rho[i] -= o.g_rho[i], g_x[i] -= o.g_x[i];
  for (int i = 0; i < 2; ++i) p[i] -= o.p[i];
  return *this;
}

namespace {
// Lateral direction and 1/|rho|; at rho = 0 the odd scalars vanish and their ratio to |rho| is
// their derivative, so any direction gives the same tensors.
struct Lateral {
  Eigen::Vector2d e;
  double r;
  bool at_axis;
};
Lateral lateral(const Eigen::Vector2d& rho) {
  const double r = rho.norm();
  if (r < 1e-14) return {Eigen::Vector2d(1.0, 0.0), r, true};
  return {rho / r, r, false};
}
}  // namespace

Eigen::Matrix3d assemble_tensor(const WallScalars& s, const Eigen::Vector2d& rho) {
  const Lateral L = lateral(rho);
  Eigen::Matrix3d G;
  G(0, 0) = s.g[0];
  for (int a = 0; a < 2; ++a) {
    G(1 + a, 0) = s.g[1] * L.e[a];
    G(0, 1 + a) = s.g[2] * L.e[a];
    for (int b = 0; b < 2; ++b) G(1 + a, 1 + b) = (a == b ? s.g[3] : 0.0) + s.g[4] * L.e[a] * L.e[b];
  }
  return G;
}

std::array<Eigen::Matrix3d, 3> assemble_stress(const WallScalars& s, const Eigen::Vector2d& rho) {
  const Lateral L = lateral(rho);
  // g/|rho| for the odd scalars g1, g2 and the rhat rhat scalar g4 (which is O(rho^2))
  const double q1 = L.at_axis ? s.g_rho[1] : s.g[1] / L.r;
  const double q2 = L.at_axis ? s.g_rho[2] : s.g[2] / L.r;
  const double q4 = L.at_axis ? 0.0 : s.g[4] / L.r;
  const Eigen::Vector2d& e = L.e;
  auto proj = [&](int a, int c) { return (a == c ? 1.0 : 0.0) - e[a] * e[c]; };
  // dG[m](i, j) = dG_ij/dx_m at the target
  std::array<Eigen::Matrix3d, 3> dG;
  // m = 0: the wall-normal derivative
  {
    WallScalars d;
    d.g = s.g_x;
    dG[0] = assemble_tensor(d, rho);
  }
  for (int c = 0; c < 2; ++c) {
    Eigen::Matrix3d& D = dG[1 + c];
    D(0, 0) = s.g_rho[0] * e[c];
    for (int a = 0; a < 2; ++a) {
      D(1 + a, 0) = s.g_rho[1] * e[a] * e[c] + q1 * proj(a, c);
      D(0, 1 + a) = s.g_rho[2] * e[a] * e[c] + q2 * proj(a, c);
      for (int b = 0; b < 2; ++b)
        D(1 + a, 1 + b) = (a == b ? s.g_rho[3] * e[c] : 0.0) + s.g_rho[4] * e[a] * e[b] * e[c] +
                          q4 * (proj(a, c) * e[b] + e[a] * proj(b, c));
    }
  }
  const Eigen::Vector3d P(s.p[0], s.p[1] * e[0], s.p[1] * e[1]);
  std::array<Eigen::Matrix3d, 3> T;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) T[i](j, k) = (j == k ? -P[i] : 0.0) + dG[k](j, i) + dG[j](k, i);
  return T;
}

WallScalars stokeslet_scalars(double rho, double xt, double xs) {
  WallScalars w;
  const double s = xt - xs, r2 = rho * rho + s * s, r = std::sqrt(r2), i1 = 1.0 / r, i3 = i1 * i1 * i1,
               i5 = i3 * i1 * i1;
  w.g[0] = i1 + s * s * i3;
  w.g[1] = w.g[2] = rho * s * i3;
  w.g[3] = i1;
  w.g[4] = rho * rho * i3;
  w.g_rho[0] = -rho * i3 - 3.0 * s * s * rho * i5;
  w.g_rho[1] = w.g_rho[2] = s * i3 - 3.0 * rho * rho * s * i5;
  w.g_rho[3] = -rho * i3;
  w.g_rho[4] = 2.0 * rho * i3 - 3.0 * rho * rho * rho * i5;
  w.g_x[0] = s * i3 - 3.0 * s * s * s * i5;
  w.g_x[1] = w.g_x[2] = rho * i3 - 3.0 * rho * s * s * i5;
  w.g_x[3] = -s * i3;
  w.g_x[4] = -3.0 * rho * rho * s * i5;
  w.p[0] = 2.0 * s * i3;
  w.p[1] = 2.0 * rho * i3;
  return w;
}

WallScalars reflected(const WallScalars& s) {
  // x -> -x: G_00, G_ab even; G_a0, G_0a odd; d/dx_t flips the sign once more; P_0 odd, P_a even
  WallScalars r = s;
  const double sg[5] = {1.0, -1.0, -1.0, 1.0, 1.0};
  for (int i = 0; i < 5; ++i) {
    r.g[i] = sg[i] * s.g[i];
    r.g_rho[i] = sg[i] * s.g_rho[i];
    r.g_x[i] = -sg[i] * s.g_x[i];
  }
  r.p[0] = -s.p[0];
  r.p[1] = s.p[1];
  return r;
}

WallScalars hele_shaw(double rho, double xt, double xs, double H) {
  WallScalars s;
  const double c = xs * (H - xs), H3 = H * H * H;
  const double A = 12.0 * xt * (H - xt) * c / H3, Ax = 12.0 * (H - 2.0 * xt) * c / H3;
  const double r2 = rho * rho, r3 = r2 * rho;
  s.g[3] = -A / r2;
  s.g[4] = 2.0 * A / r2;
  s.g_rho[3] = 2.0 * A / r3;
  s.g_rho[4] = -4.0 * A / r3;
  s.g_x[3] = -Ax / r2;
  s.g_x[4] = 2.0 * Ax / r2;
  s.p[1] = 24.0 * c / (H3 * rho);
  return s;
}

}  // namespace bics::kernels
