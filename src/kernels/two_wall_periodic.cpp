#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "bics/kernels/two_wall.hpp"
#include "bics/kernels/two_wall_spectral.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"
#include "lagrange.hpp"
#include "pair_sums.hpp"

namespace bics::kernels {

namespace {
using cd = std::complex<double>;
// cot(w) and csc^2(w) without overflow, from q = exp(2iw) (Im w >= 0) or exp(-2iw) (|q| <= 1)
struct Trig {
  cd cot, csc2;
};
Trig trig(cd w) {
  const bool upper = w.imag() >= 0;
  const cd q = std::exp(upper ? cd(0, 2) * w : cd(0, -2) * w);
  const cd cot = upper ? cd(0, 1) * (q + 1.0) / (q - 1.0) : cd(0, 1) * (1.0 + q) / (1.0 - q);
  return {cot, -4.0 * q / ((1.0 - q) * (1.0 - q))};
}
Eigen::Matrix2d dipole(const Eigen::Vector2d& r) {
  const double r2 = r.squaredNorm();
  return (2.0 * r * r.transpose() / r2 - Eigen::Matrix2d::Identity()) / r2;
}
}  // namespace

PeriodicTwoWall::PeriodicTwoWall(const TwoWallKernel& base, double Ly, double Lz, double rho_c)
    : base_(base), Ly_(Ly), Lz_(Lz), rho_c_(rho_c) {
  require(Ly > 0 && Lz > 0, "periodic two-wall kernel: the box lengths must be positive");
  if (rho_c_ <= 0) {
    require(base.table() != nullptr, "periodic two-wall kernel: give rho_c for an exact base kernel");
    rho_c_ = base.table()->rho_far();
  }
  // Table of the lattice sums without the central term over the box plus a margin m (a pair of
  // points of two cells shifted to their nearest images may lie up to a cell size beyond half
  // the box). Their nearest singularity is then d >= L/2 - m away; a stencil of 6 nodes
  // (degree 5) at spacing h interpolates 1/d^n to about C (h/d)^6 relative; h = d (tol/1e5)^(1/6)
  // keeps f2 a thousand times below the tolerance (measured) and f3 below it.
  const double L = std::min(Ly, Lz), m = std::min(3.0, 0.25 * L), d = 0.5 * L - m;
  const double tol = base.table() ? base.table()->tol() : 1e-10;
  h_ = d * std::pow(tol / 1e5, 1.0 / 6.0);
  // the interval [-L/2 - m, L/2 + m] and three nodes beyond each end to keep stencils centred
  ny_ = int(std::ceil((Ly + 2 * m) / h_)) + 7, nz_ = int(std::ceil((Lz + 2 * m) / h_)) + 7;
  ylo_ = -0.5 * Ly - m - 3 * h_, zlo_ = -0.5 * Lz - m - 3 * h_;
  lattice_.resize(std::size_t(ny_) * nz_ * 6);
  for (int i = 0; i < ny_; ++i)
    for (int j = 0; j < nz_; ++j) {
      const LatticeSums s = lattice_sums({ylo_ + i * h_, zlo_ + j * h_}, true);
      double* v = lattice_.data() + (std::size_t(i) * nz_ + j) * 6;
      v[0] = s.f1.real(), v[1] = s.f1.imag(), v[2] = s.f2.real(), v[3] = s.f2.imag(), v[4] = s.f3.real(),
      v[5] = s.f3.imag();
    }
}

PeriodicTwoWall::LatticeSums PeriodicTwoWall::lattice_sums(const Eigen::Vector2d& rho, bool exclude_central) const {
  // f = sum_m log sin(k (zeta - i m Ly)), k = pi/Lz: f' = k cot, f'' = -k^2 csc^2,
  // f''' = 2 k^3 csc^2 cot per row; the central term of log r is log zeta (1/zeta, -1/zeta^2, 2/zeta^3)
  const double k = M_PI / Lz_;
  const cd zeta(rho[1], rho[0]);
  const cd w = k * zeta;
  LatticeSums s;
  if (!exclude_central) {
    const Trig t = trig(w);
    s = {k * t.cot, -k * k * t.csc2, 2.0 * k * k * k * t.csc2 * t.cot};
  } else if (std::abs(w) < 0.1) {
    // cot w - 1/w and csc^2 w - 1/w^2 by their series (error below 1e-12 relative)
    const cd w2 = w * w;
    s.f1 = -k * w * (1.0 / 3.0 + w2 * (1.0 / 45.0 + w2 * (2.0 / 945.0 + w2 / 4725.0)));
    s.f2 = -k * k * (1.0 / 3.0 + w2 * (1.0 / 15.0 + w2 * (2.0 / 189.0 + w2 / 675.0)));
    s.f3 = -k * k * k * w * (2.0 / 15.0 + w2 * (8.0 / 189.0 + w2 * (6.0 / 675.0 + w2 * 16.0 / 10395.0)));
  } else {
    const Trig t = trig(w);
    s = {k * t.cot - 1.0 / zeta, -k * k * t.csc2 + 1.0 / (zeta * zeta),
         2.0 * k * k * k * t.csc2 * t.cot - 2.0 / (zeta * zeta * zeta)};
  }
  for (int m = 1; m < 10000; ++m) {
    const Trig a = trig(k * (zeta - cd(0, m * Ly_))), b = trig(k * (zeta + cd(0, m * Ly_)));
    const cd t1 = k * (a.cot + b.cot), t2 = -k * k * (a.csc2 + b.csc2),
             t3 = 2.0 * k * k * k * (a.csc2 * a.cot + b.csc2 * b.cot);
    s.f1 += t1, s.f2 += t2, s.f3 += t3;
    if (std::abs(t1) < 1e-17 * k && std::abs(t2) < 1e-17 * k * k && std::abs(t3) < 1e-17 * k * k * k) break;
  }
  return s;
}

PeriodicTwoWall::LatticeSums PeriodicTwoWall::lattice_sums_excluding_central(const Eigen::Vector2d& rho) const {
  const double ty = (rho[0] - ylo_) / h_, tz = (rho[1] - zlo_) / h_;
  if (ty < 3.0 || tz < 3.0 || ty > ny_ - 4.0 || tz > nz_ - 4.0) return lattice_sums(rho, true);
  constexpr int n = 6;
  const int i0 = stencil_start(ty, ny_, n), j0 = stencil_start(tz, nz_, n);
  double wy[kMaxSten], dwy[kMaxSten], wz[kMaxSten], dwz[kMaxSten];
  lagrange(ty, i0, n, wy, dwy);
  lagrange(tz, j0, n, wz, dwz);
  double v[6] = {0};
  for (int a = 0; a < n; ++a) {
    const double* row = lattice_.data() + (std::size_t(i0 + a) * nz_ + j0) * 6;
    double va[6] = {0};
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < 6; ++c) va[c] += wz[b] * row[6 * b + c];
    for (int c = 0; c < 6; ++c) v[c] += wy[a] * va[c];
  }
  return {cd(v[0], v[1]), cd(v[2], v[3]), cd(v[4], v[5])};
}

Eigen::Matrix2d PeriodicTwoWall::from_f2(cd f2) const {
  // (2 rr/r^2 - I)/r^2 = -grad grad log r: D_yy = Re f'', D_zz = -Re f'', D_yz = Im f''. Summing rows
  // along z first is the conditionally convergent sum of a slab normal to y; the periodic-pressure
  // (Ewald) value, the one for a box without a mean pressure gradient, adds the slab's
  // depolarization 2 pi/(Ly Lz) e_y e_y.
  Eigen::Matrix2d D;
  D(0, 0) = f2.real() + 2.0 * M_PI / (Ly_ * Lz_);
  D(1, 1) = -f2.real();
  D(0, 1) = D(1, 0) = f2.imag();
  return D;
}

Eigen::Matrix2d PeriodicTwoWall::dipole_lattice(const Eigen::Vector2d& rho, bool exclude_central) const {
  return from_f2(lattice_sums(rho, exclude_central).f2);
}

Eigen::Matrix2d PeriodicTwoWall::dipole_lattice_excluding_central(const Eigen::Vector2d& rho) const {
  return from_f2(lattice_sums_excluding_central(rho).f2);
}

namespace {
// the images (m, n) != (0, 0) of the source within rho_c of the target (lateral offset rho)
template <class F>
void for_near_images(const Eigen::Vector2d& rho, double Ly, double Lz, double rho_c, F&& f) {
  const int mmax = int(std::ceil((rho_c + std::abs(rho[0])) / Ly)),
            nmax = int(std::ceil((rho_c + std::abs(rho[1])) / Lz));
  for (int m = -mmax; m <= mmax; ++m)
    for (int n = -nmax; n <= nmax; ++n) {
      if (m == 0 && n == 0) continue;
      const Eigen::Vector2d r = rho - Eigen::Vector2d(m * Ly, n * Lz);
      if (r.norm() < rho_c) f(r, Eigen::Vector3d(0.0, m * Ly, n * Lz));
    }
}
}  // namespace

Eigen::Matrix3d PeriodicTwoWall::periodic_part(const Eigen::Vector3d& x, const Eigen::Vector3d& y) const {
  const double H = base_.gap();
  const Eigen::Vector2d rho(x[1] - y[1], x[2] - y[2]);
  const double xt = x[0] + 0.5 * H, xs = y[0] + 0.5 * H;
  const double A = 12.0 * xt * (H - xt) * xs * (H - xs) / (H * H * H);
  // the Hele-Shaw dipoles of all images but (0, 0)
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  G.block<2, 2>(1, 1) = A * dipole_lattice_excluding_central(rho);
  // G minus Hele-Shaw for the other images within rho_c (beyond, below the tolerance)
  const TwoWallTable* table = base_.table();
  for_near_images(rho, Ly_, Lz_, rho_c_, [&](const Eigen::Vector2d& r, const Eigen::Vector3d& L) {
    const double rn = r.norm();
    if (table && rn >= table->rho_mid()) {
      G += assemble_tensor(table->beyond_hele_shaw(rn, x[0], y[0]), r);
    } else {
      G += base_.tensor(x, y + L, false);
      G.block<2, 2>(1, 1) -= A * dipole(r);
    }
  });
  return G;
}

Eigen::Matrix3d PeriodicTwoWall::tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y, bool regular) const {
  return base_.tensor(x, y, regular) + periodic_part(x, y);
}

std::array<Eigen::Matrix3d, 3> PeriodicTwoWall::periodic_stress(const Eigen::Vector3d& y,
                                                                const Eigen::Vector3d& x) const {
  // stress at y (heights and derivatives of the "target" of the kernel) of the images of a force at x
  const double H = base_.gap();
  const Eigen::Vector2d rho(y[1] - x[1], y[2] - x[2]);
  const double xt = y[0] + 0.5 * H, xs = x[0] + 0.5 * H, c = xs * (H - xs), H3 = H * H * H;
  const double A = 12.0 * xt * (H - xt) * c / H3, Ax = 12.0 * (H - 2.0 * xt) * c / H3, B = 24.0 * c / H3;
  // Hele-Shaw lattice part: G_ab = A D_ab, P_a = B g_a with g the periodic gradient of sum log r
  // (its y-component loses the linear growth 2 pi y/(Ly Lz) of the paired rows: D = -grad g)
  const LatticeSums s = lattice_sums_excluding_central(rho);
  const double e = 2.0 * M_PI / (Ly_ * Lz_);
  const Eigen::Matrix2d D = from_f2(s.f2);
  Eigen::Matrix2d Dy, Dz;  // d/dy and d/dz of D
  Dy << -s.f3.imag(), s.f3.real(), s.f3.real(), s.f3.imag();
  Dz << s.f3.real(), s.f3.imag(), s.f3.imag(), -s.f3.real();
  const Eigen::Vector3d P(0.0, B * (-s.f1.imag() - e * rho[0]), B * s.f1.real());
  std::array<Eigen::Matrix3d, 3> dG;  // dG[m](i, j) = dG_ij/dx_m at y
  for (auto& g : dG) g.setZero();
  dG[0].block<2, 2>(1, 1) = Ax * D;
  dG[1].block<2, 2>(1, 1) = A * Dy;
  dG[2].block<2, 2>(1, 1) = A * Dz;
  std::array<Eigen::Matrix3d, 3> T;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) T[i](j, k) = (j == k ? -P[i] : 0.0) + dG[k](j, i) + dG[j](k, i);
  // stress of G minus Hele-Shaw for the other images within rho_c
  const TwoWallTable* table = base_.table();
  for_near_images(rho, Ly_, Lz_, rho_c_, [&](const Eigen::Vector2d& r, const Eigen::Vector3d& L) {
    const double rn = r.norm();
    std::array<Eigen::Matrix3d, 3> Ti;
    if (table && rn >= table->rho_mid()) {
      Ti = assemble_stress(table->beyond_hele_shaw(rn, y[0], x[0], true), r);
    } else {
      Ti = base_.stress(y, x + L, false);
      const std::array<Eigen::Matrix3d, 3> Th = assemble_stress(hele_shaw(rn, xt, xs, H), r);
      for (int i = 0; i < 3; ++i) Ti[i] -= Th[i];
    }
    for (int i = 0; i < 3; ++i) T[i] += Ti[i];
  });
  return T;
}

std::array<Eigen::Matrix3d, 3> PeriodicTwoWall::stress(const Eigen::Vector3d& y, const Eigen::Vector3d& x,
                                                       bool regular) const {
  std::array<Eigen::Matrix3d, 3> T = base_.stress(y, x, regular);
  const std::array<Eigen::Matrix3d, 3> Tp = periodic_stress(y, x);
  for (int i = 0; i < 3; ++i) T[i] += Tp[i];
  return T;
}

PeriodicTwoWallKernel::PeriodicTwoWallKernel(double gap, const TwoWallTable::Options& opt, double Ly, double Lz)
    : base_(gap, opt), per_(base_, Ly, Lz), Ly_(Ly), Lz_(Lz) {}
PeriodicTwoWallKernel::~PeriodicTwoWallKernel() = default;

void PeriodicTwoWallKernel::enable_spectral_smooth(double tol) {
  // the solver brings each source cell to its image nearest the target cell (by the cells'
  // centres), so the points of any other image are at least half the shorter side less two cell
  // radii away: 1.3 R bounds a capsule's and a red cell's (the Evans-Fung shape's 1.19 R). In
  // larger boxes d stops at 2.2 W, the pairs' cutoff: beyond it a smaller xi would only lengthen
  // the pair sums, as the walls' exp(-k W) sets k_max there
  TwoWallSpectral::Options o;
  o.tol = tol;
  const double d_box = 0.5 * std::min(Ly_, Lz_) - 2.6;
  o.min_image_distance = std::min(d_box, 2.2 * base_.gap());
  require(d_box > 1.0,
          "numerics.wall_smooth = \"spectral\" needs a box whose shorter side exceeds 7.2 R "
          "(cells of radius 1.3 and their images apart); use wall_smooth = \"table\"");
  spectral_ = std::make_unique<TwoWallSpectral>(base_.gap(), Ly_, Lz_, o);
  sum_ = std::make_unique<TwoWallSpectralSum>(*spectral_, tol);
}

std::string PeriodicTwoWallKernel::name() const {
  std::ostringstream s;
  s << base_.name() << ", periodic box " << Ly_ << " x " << Lz_;
  return s.str();
}

Eigen::Vector3d PeriodicTwoWallKernel::lattice_shift(const Eigen::Vector3d& d) const {
  return {0.0, Ly_ * std::round(d[1] / Ly_), Lz_ * std::round(d[2] / Lz_)};
}

void PeriodicTwoWallKernel::stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event("KernelTwoWallPeriodic"));
  add_stokeslet_sums(x, y, q, u,
                     [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return per_.tensor(a, b, false); });
}
void PeriodicTwoWallKernel::regular_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event("KernelTwoWallPeriodic"));
  add_stokeslet_sums(x, y, q, u,
                     [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return per_.tensor(a, b, true); });
}
void PeriodicTwoWallKernel::image_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  base_.image_stokeslet(x, y, q, u);
}
void PeriodicTwoWallKernel::smooth_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event("KernelTwoWallPeriodic"));
  add_stokeslet_sums(x, y, q, u, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return Eigen::Matrix3d(base_.smooth_tensor(a, b) + per_.periodic_part(a, b));
  });
}
void PeriodicTwoWallKernel::stresslet(const Points& x, const Points& y, const Points& n, const Points& m,
                                      Points& u) const {
  log::Scope scope(log::event("KernelTwoWallPeriodic"));
  add_stresslet_sums(x, y, n, m, u,
                     [&](const Eigen::Vector3d& ys, const Eigen::Vector3d& xt) { return per_.stress(ys, xt, false); });
}
void PeriodicTwoWallKernel::regular_stresslet(const Points& x, const Points& y, const Points& n, const Points& m,
                                              Points& u) const {
  log::Scope scope(log::event("KernelTwoWallPeriodic"));
  add_stresslet_sums(x, y, n, m, u,
                     [&](const Eigen::Vector3d& ys, const Eigen::Vector3d& xt) { return per_.stress(ys, xt, true); });
}
void PeriodicTwoWallKernel::image_stresslet(const Points& x, const Points& y, const Points& n, const Points& m,
                                            Points& u) const {
  base_.image_stresslet(x, y, n, m, u);
}
void PeriodicTwoWallKernel::smooth_stresslet(const Points& x, const Points& y, const Points& n, const Points& m,
                                             Points& u) const {
  log::Scope scope(log::event("KernelTwoWallPeriodic"));
  add_stresslet_sums(x, y, n, m, u, [&](const Eigen::Vector3d& ys, const Eigen::Vector3d& xt) {
    std::array<Eigen::Matrix3d, 3> T = base_.smooth_stress(ys, xt);
    const std::array<Eigen::Matrix3d, 3> Tp = per_.periodic_stress(ys, xt);
    for (int i = 0; i < 3; ++i) T[i] += Tp[i];
    return T;
  });
}

}  // namespace bics::kernels
