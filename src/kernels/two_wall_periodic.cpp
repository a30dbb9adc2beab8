#include <cmath>
#include <complex>

#include <sstream>

#include "bics/kernels/blake.hpp"
#include "bics/kernels/two_wall.hpp"
#include "bics/util/log.hpp"
#include "pair_sums.hpp"
#include "bics/util/error.hpp"

namespace bics::kernels {

namespace {
using cd = std::complex<double>;
// csc^2(w) without overflow: -4 q/(1 - q)^2 with q = exp(2iw) (Im w >= 0) or exp(-2iw)
cd csc2(cd w) {
  const cd q = std::exp(w.imag() >= 0 ? cd(0, 2) * w : cd(0, -2) * w);
  return -4.0 * q / ((1.0 - q) * (1.0 - q));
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
}

Eigen::Matrix2d PeriodicTwoWall::dipole_lattice(const Eigen::Vector2d& rho, bool exclude_central) const {
  // (2 rr/r^2 - I)/r^2 = -grad grad log r; with zeta = z + i y the lattice sum of log r is
  // Re sum_m log sin(pi (zeta - i m Ly)/Lz) (up to terms linear in y that the second derivatives
  // remove), whose second derivative is F2 = -(pi/Lz)^2 sum_m csc^2(pi (zeta - i m Ly)/Lz), and
  // D_zz = -Re F2, D_yy = Re F2, D_yz = Im F2.
  const double k = M_PI / Lz_;
  const cd zeta(rho[1], rho[0]);
  const cd w = k * zeta;
  cd F2;
  if (!exclude_central) F2 = -k * k * csc2(w);
  else if (std::abs(w) < 0.1) F2 = -k * k * (1.0 / 3.0 + w * w / 15.0 + 2.0 * w * w * w * w / 189.0);  // csc^2 w - 1/w^2
  else F2 = -k * k * (csc2(w) - 1.0 / (w * w));
  for (int m = 1; m < 10000; ++m) {
    const cd t = -k * k * (csc2(k * (zeta - cd(0, m * Ly_))) + csc2(k * (zeta + cd(0, m * Ly_))));
    F2 += t;
    if (std::abs(t) < 1e-18 * std::abs(F2) + 1e-300) break;
  }
  Eigen::Matrix2d D;
  D(0, 0) = F2.real();   // yy
  D(1, 1) = -F2.real();  // zz
  D(0, 1) = D(1, 0) = F2.imag();
  // Summing rows along z first is the conditionally convergent sum of a slab normal to y; the
  // periodic-pressure (Ewald) value, the one for a box without a mean pressure gradient, adds the
  // slab's depolarization 2 pi/(Ly Lz) e_y e_y.
  D(0, 0) += 2.0 * M_PI / (Ly_ * Lz_);
  return D;
}

Eigen::Matrix3d PeriodicTwoWall::tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y, bool regular) const {
  const double H = base_.gap();
  const Eigen::Vector2d rho(x[1] - y[1], x[2] - y[2]);
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  Eigen::Matrix2d near_dipoles = Eigen::Matrix2d::Zero();
  const int mmax = int(std::ceil((rho_c_ + std::abs(rho[0])) / Ly_)), nmax = int(std::ceil((rho_c_ + std::abs(rho[1])) / Lz_));
  for (int m = -mmax; m <= mmax; ++m)
    for (int n = -nmax; n <= nmax; ++n) {
      const Eigen::Vector2d r = rho - Eigen::Vector2d(m * Ly_, n * Lz_);
      if (r.norm() >= rho_c_) continue;
      const Eigen::Vector3d yi(y[0], y[1] + m * Ly_, y[2] + n * Lz_);
      G += base_.tensor(x, yi, regular && m == 0 && n == 0);
      if (m != 0 || n != 0) near_dipoles += dipole(r);
    }
  // the far images: their Hele-Shaw dipoles, summed over the lattice
  const double xt = x[0] + 0.5 * H, xs = y[0] + 0.5 * H;
  const double A = 12.0 * xt * (H - xt) * xs * (H - xs) / (H * H * H);
  // the lattice sum without the image (0, 0), which is added back when it is a far image
  Eigen::Matrix2d far = dipole_lattice(rho, true) - near_dipoles;
  if (rho.norm() >= rho_c_) far += dipole(rho);
  G.block<2, 2>(1, 1) += A * far;
  return G;
}

PeriodicTwoWallKernel::PeriodicTwoWallKernel(double gap, const TwoWallTable::Options& opt, double Ly, double Lz)
    : base_(gap, opt), per_(base_, Ly, Lz), Ly_(Ly), Lz_(Lz) {}

std::string PeriodicTwoWallKernel::name() const {
  std::ostringstream s;
  s << base_.name() << ", periodic box " << Ly_ << " x " << Lz_;
  return s.str();
}

Eigen::Vector3d PeriodicTwoWallKernel::lattice_shift(const Eigen::Vector3d& d) const {
  return {0.0, Ly_ * std::round(d[1] / Ly_), Lz_ * std::round(d[2] / Lz_)};
}

namespace {
[[noreturn]] void no_double_layer() {
  throw Error("the periodic two-wall kernel has no double layer yet: in a periodic box every cell must be deformable "
              "with viscosity_ratio = 1");
}
}  // namespace

void PeriodicTwoWallKernel::stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event("KernelTwoWallPeriodic"));
  add_stokeslet_sums(x, y, q, u, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return per_.tensor(a, b, false); });
}
void PeriodicTwoWallKernel::regular_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event("KernelTwoWallPeriodic"));
  add_stokeslet_sums(x, y, q, u, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return per_.tensor(a, b, true); });
}
void PeriodicTwoWallKernel::image_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  base_.image_stokeslet(x, y, q, u);
}
void PeriodicTwoWallKernel::smooth_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const {
  log::Scope scope(log::event("KernelTwoWallPeriodic"));
  const double h = 0.5 * base_.gap();
  add_stokeslet_sums(x, y, q, u, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return Eigen::Matrix3d(per_.tensor(a, b, true) - blake_tensor(a, b, -h, 1, true) - blake_tensor(a, b, h, -1, true));
  });
}
void PeriodicTwoWallKernel::stresslet(const Points&, const Points&, const Points&, const Points&, Points&) const {
  no_double_layer();
}

}  // namespace bics::kernels
