// The two-wall (Liron-Mochon) Green's function against exact properties and published values
// (docs/theory.md section 10).
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <random>

#include "bics/kernels/blake.hpp"
#include "bics/kernels/two_wall.hpp"
#include "support/stokeslet.hpp"

using namespace bics;
using kernels::TwoWallKernel;

namespace {
double max_abs(const std::array<Eigen::Matrix3d, 3>& T) {
  double m = 0;
  for (const auto& t : T) m = std::max(m, t.cwiseAbs().maxCoeff());
  return m;
}

TwoWallKernel fast_kernel(double W, double tol) {
  kernels::TwoWallTable::Options o;
  o.tol = tol;
  return TwoWallKernel(W, o);
}

// relative errors of the fast kernel's G (x, y) and stress kernel at y against the exact one's
std::pair<double, double> fast_error(const TwoWallKernel& exact, const TwoWallKernel& fast, const Eigen::Vector3d& x,
                                     const Eigen::Vector3d& y) {
  const Eigen::Matrix3d ge = exact.tensor(x, y, false), gf = fast.tensor(x, y, false);
  const auto te = exact.stress(y, x, false), tf = fast.stress(y, x, false);
  double d = 0;
  for (int a = 0; a < 3; ++a) d = std::max(d, (te[a] - tf[a]).cwiseAbs().maxCoeff());
  return {(ge - gf).cwiseAbs().maxCoeff() / ge.cwiseAbs().maxCoeff(), d / max_abs(te)};
}
}  // namespace

TEST_CASE("Two walls: G vanishes on both walls and is symmetric", "[kernels][walls]") {
  const double W = 3.0;
  const TwoWallKernel G(W);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(-0.49, 0.49), L(-2.0, 2.0);
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector3d y(W * U(gen), L(gen), L(gen)), x(W * U(gen), L(gen), L(gen));
    for (double wall : {-0.5 * W, 0.5 * W}) {
      const Eigen::Vector3d on(wall, L(gen), L(gen));
      CHECK(G.tensor(on, y, false).cwiseAbs().maxCoeff() < 1e-12);
    }
    CHECK((G.tensor(x, y, false) - G.tensor(y, x, false).transpose()).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("Two walls: divergence-free, Stokes equations, and the stress kernel's derivatives", "[kernels][walls]") {
  // Central differences (h = 1e-3, fourth order) of the exact evaluator: div G = 0, lap G = grad P,
  // and the analytic velocity gradients in the stress kernel T = -P I + grad G + grad G^T.
  const double W = 2.0, e = 1e-3;
  const TwoWallKernel G(W);
  const Eigen::Vector3d y(0.35, 0.1, -0.2);
  for (const Eigen::Vector3d& x :
       {Eigen::Vector3d(-0.4, 0.5, 0.3), Eigen::Vector3d(0.6, -0.2, 0.9), Eigen::Vector3d(0.1, 0.1, -0.1)}) {
    auto d = [&](int a) {
      Eigen::Vector3d h = Eigen::Vector3d::Zero();
      h[a] = e;
      return Eigen::Matrix3d((8.0 * (G.tensor(x + h, y, false) - G.tensor(x - h, y, false)) -
                              (G.tensor(x + 2 * h, y, false) - G.tensor(x - 2 * h, y, false))) /
                             (12.0 * e));
    };
    const std::array<Eigen::Matrix3d, 3> dG = {d(0), d(1), d(2)};  // dG[m](i, j) = dG_ij/dx_m
    Eigen::Vector3d div = Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a) div += dG[a].row(a).transpose();
    const double scale = G.tensor(x, y, false).cwiseAbs().maxCoeff() / (x - y).norm();
    CHECK(div.norm() < 1e-7 * scale);
    // stress kernel at the field point x of a force at y: T[i](j, k) = -delta_jk P_i + dG_ji/dx_k + dG_ki/dx_j
    const auto T = G.stress(x, y, false);
    // the symmetric part of the gradient must match; the trace gives -3 P_i
    for (int i = 0; i < 3; ++i) {
      Eigen::Matrix3d sym;
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) sym(j, k) = dG[k](j, i) + dG[j](k, i);
      const Eigen::Matrix3d dev = T[i] - Eigen::Matrix3d::Identity() * (T[i].trace() / 3.0);
      const Eigen::Matrix3d devfd = sym - Eigen::Matrix3d::Identity() * (sym.trace() / 3.0);
      CHECK((dev - devfd).cwiseAbs().maxCoeff() < 1e-7 * max_abs(T));
    }
    // lap G = grad P, with P_i = -trace(T_i)/3 (divergence-free flow), by second differences
    Eigen::Matrix3d lap = Eigen::Matrix3d::Zero();
    const double e2 = 2e-3;
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3d h = Eigen::Vector3d::Zero();
      h[a] = e2;
      lap += (-(G.tensor(x + 2 * h, y, false) + G.tensor(x - 2 * h, y, false)) +
              16.0 * (G.tensor(x + h, y, false) + G.tensor(x - h, y, false)) - 30.0 * G.tensor(x, y, false)) /
             (12.0 * e2 * e2);
    }
    for (int m = 0; m < 3; ++m) {
      Eigen::Vector3d h = Eigen::Vector3d::Zero();
      h[m] = e;
      for (int i = 0; i < 3; ++i) {
        auto P = [&](const Eigen::Vector3d& p) { return -G.stress(p, y, false)[i].trace() / 3.0; };
        const double dP = (8.0 * (P(x + h) - P(x - h)) - (P(x + 2 * h) - P(x - 2 * h))) / (12.0 * e);
        CHECK(std::abs(lap(m, i) - dP) < 2e-5 * max_abs(T) / (x - y).norm());
      }
    }
  }
}

TEST_CASE("Two walls: Hele-Shaw far field and the exp(-4.21239 rho/W) decay of the normal component",
          "[kernels][walls]") {
  const double W = 2.0;
  const TwoWallKernel G(W);
  // far field for forces along the walls (docs/theory.md section 10): 12 x'(W-x') x0'(W-x0')/W^3 (2 rr/rho^2 - I)/rho^2
  const Eigen::Vector3d y(-0.3, 0.0, 0.0), x(0.45, 10.0 * W * std::cos(0.7), 10.0 * W * std::sin(0.7));
  const Eigen::Vector2d rho(x[1] - y[1], x[2] - y[2]);
  const double r = rho.norm(), c = 12.0 * (x[0] + 1) * (W - x[0] - 1) * (y[0] + 1) * (W - y[0] - 1) / std::pow(W, 3);
  const Eigen::Matrix3d g = G.tensor(x, y, false);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const double hs = c * (2.0 * rho[a] * rho[b] / (r * r) - (a == b ? 1.0 : 0.0)) / (r * r);
      CHECK(g(1 + a, 1 + b) == Approx(hs).epsilon(1e-8).margin(1e-12));
    }
  CHECK(std::abs(g(0, 0)) < 1e-14);
  // normal-normal component at the mid-plane: sqrt(rho) G_nn ~ Re[A exp(-(4.21239 - 2.25073 i) rho/W)];
  // a two-term recurrence through four samples gives the complex rate
  const double d = 0.25 * W;
  double f[4];
  for (int n = 0; n < 4; ++n) {
    const double rn = 2.5 * W + n * d;
    f[n] = std::sqrt(rn) * G.tensor(Eigen::Vector3d(0.0, rn, 0.0), Eigen::Vector3d::Zero(), false)(0, 0);
  }
  // f[n+2] = c1 f[n+1] + c0 f[n] for n = 0, 1
  const double det = f[1] * f[1] - f[0] * f[2];
  const double c1 = (f[2] * f[1] - f[3] * f[0]) / det, c0 = (f[1] * f[3] - f[2] * f[2]) / det;
  const std::complex<double> z = 0.5 * (c1 + std::sqrt(std::complex<double>(c1 * c1 + 4 * c0)));
  const double alpha = -std::log(std::abs(z)) / d * W, beta = std::abs(std::arg(z)) / d * W;
  INFO("decay rate " << alpha << " (4.21239), wavenumber " << beta << " (2.25073)");
  CHECK(alpha == Approx(4.21239).epsilon(1e-2));
  CHECK(beta == Approx(2.25073).epsilon(2e-2));
}

TEST_CASE("Two walls: Blake's kernel when the other wall is far, free space when both are", "[kernels][walls]") {
  // source and target 1 and 1.5 above the lower wall of a gap of 400: the upper wall's effect is O(1/W)
  for (double W : {100.0, 400.0}) {
    const TwoWallKernel G(W);
    const Eigen::Vector3d y(-0.5 * W + 1.0, 0.0, 0.0), x(-0.5 * W + 1.5, 0.3, 0.6);
    const Eigen::Matrix3d b = kernels::blake_tensor(x, y, -0.5 * W, 1, false);
    const double err = (G.tensor(x, y, false) - b).cwiseAbs().maxCoeff();
    INFO("W = " << W << ": |G - Blake| = " << err);
    CHECK(err < 3.0 / W);
    CHECK(err > 0.0);
  }
  const double W = 1e4;
  const TwoWallKernel G(W);
  const Eigen::Vector3d y(0.2, 0.0, 0.0), x(-0.3, 0.4, 0.5);
  CHECK((G.tensor(x, y, false) - test::stokeslet(x - y)).cwiseAbs().maxCoeff() < 1e-3);
}

TEST_CASE("Two walls: the wall images summed in scalar form equal Blake's tensors of both walls", "[kernels][walls]") {
  // image_stokeslet sums both walls' images as scalars and assembles the tensor once; against the
  // general one-wall tensors, including a target straight above a source (rho = 0)
  const double W = 3.0;
  const TwoWallKernel G(W);
  std::mt19937 gen(8);
  std::uniform_real_distribution<double> h(-0.49 * W, 0.49 * W), l(-2.0, 2.0);
  kernels::Points x(6, 3), y(7, 3), q(7, 3);
  for (int i = 0; i < 6; ++i) x.row(i) << h(gen), l(gen), l(gen);
  for (int j = 0; j < 7; ++j) y.row(j) << h(gen), l(gen), l(gen), q.row(j) << l(gen), l(gen), l(gen);
  y(6, 1) = x(0, 1), y(6, 2) = x(0, 2);
  kernels::Points u = kernels::Points::Zero(6, 3), ref = kernels::Points::Zero(6, 3);
  G.image_stokeslet(x, y, q, u);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 7; ++j) {
      const Eigen::Vector3d a = x.row(i).transpose(), b = y.row(j).transpose();
      const Eigen::Matrix3d B =
          kernels::blake_tensor(a, b, -0.5 * W, 1, true) + kernels::blake_tensor(a, b, 0.5 * W, -1, true);
      ref.row(i) += (B * q.row(j).transpose()).transpose();
    }
  const double d = (u - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
  INFO("relative difference " << d);
  CHECK(d < 1e-13);
}

TEST_CASE("Two walls: Faxen's first-order coefficients from the mid-plane regular part", "[kernels][walls][slow]") {
  // c = -(3/4) l G'_aa at the mid-plane, l = W/2: 1.004 along the walls, 1.452 normal to them
  // (docs/theory.md section 5); Blake's one-wall analogue gives 9/16 and 9/8.
  const double W = 2.0, l = 1.0;
  const TwoWallKernel G(W);
  const Eigen::Matrix3d R = G.tensor(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), true);
  INFO("parallel " << -0.75 * l * R(2, 2) << ", normal " << -0.75 * l * R(0, 0));
  CHECK(-0.75 * l * R(1, 1) == Approx(1.004).epsilon(5e-4));
  CHECK(-0.75 * l * R(2, 2) == Approx(1.004).epsilon(5e-4));
  CHECK(-0.75 * l * R(0, 0) == Approx(1.452).epsilon(1e-3));
  CHECK(std::abs(R(0, 1)) + std::abs(R(1, 2)) + std::abs(R(0, 2)) < 1e-13);
}

TEST_CASE("Two walls: the tabulated kernel against the exact one, bulk and near-wall pairs", "[kernels][walls][slow]") {
  const double W = 3.0, tol = 1e-6;
  const TwoWallKernel exact(W), fast = fast_kernel(W, tol);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> U(-0.49, 0.49), u01(0.0, 1.0), L(-1.0, 1.0);
  double eg = 0, et = 0;
  for (int i = 0; i < 120; ++i) {
    const double lat = i % 3 == 0 ? 8.0 : 2.0;  // some pairs beyond the table's near part and far cut
    Eigen::Vector3d x(W * U(gen), lat * L(gen), lat * L(gen)), y(W * U(gen), lat * L(gen), lat * L(gen));
    auto near_wall = [&]() { return (0.5 * W - W * (0.01 + 0.04 * u01(gen))) * (L(gen) > 0 ? 1 : -1); };
    if (i % 4 == 1) x[0] = near_wall();  // within 0.01 ... 0.05 W of a wall
    if (i % 4 == 2) y[0] = near_wall();
    const auto [g, t] = fast_error(exact, fast, x, y);
    eg = std::max(eg, g);
    et = std::max(et, t);
  }
  INFO("max relative error: G " << eg << ", stress " << et << " (tolerance " << tol << ")");
  CHECK(eg <= tol);
  CHECK(et <= tol);
}

TEST_CASE("Two walls: the tabulated kernel at 1e-8 near both walls and with the reduced far stencils",
          "[kernels][walls][slow]") {
  // Near both walls G is small (it vanishes on each) while its parts S, the two Blake images and
  // the remainder are not; the table keeps the relative accuracy there because what it holds
  // vanishes on the walls too. Far out (rho >= rho_stencil6, rho_stencil4) it is read with smaller
  // stencils, chosen by the table to keep the tolerance.
  const double W = 3.0, tol = 1e-8;
  const TwoWallKernel exact(W), fast = fast_kernel(W, tol);
  const auto* t = fast.table();
  CHECK(t->rho_stencil6() > t->rho_mid());
  CHECK(t->rho_stencil4() >= t->rho_stencil6());
  CHECK(t->rho_stencil4() < t->rho_far());
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto near_wall = [&](int side) { return side * (0.5 * W - W * (0.01 + 0.04 * u01(gen))); };
  double e_near = 0, e_far = 0;
  for (int i = 0; i < 80; ++i) {
    const bool far = i >= 40;
    const double rho = far ? t->rho_mid() + (t->rho_far() - t->rho_mid()) * u01(gen) : W * u01(gen),
                 a = 2 * M_PI * u01(gen);
    const int side = u01(gen) < 0.5 ? 1 : -1;
    double xt = near_wall(side), xs = near_wall(i % 2 ? side : -side);  // the same wall or opposite walls
    if (far && i % 3 == 0) xt = W * (u01(gen) - 0.5);
    const Eigen::Vector3d x(xt, 0.0, 0.0), y(xs, rho * std::cos(a), rho * std::sin(a));
    const auto [g, s] = fast_error(exact, fast, x, y);
    double& e = far ? e_far : e_near;
    e = std::max({e, g, s});
  }
  INFO("max relative error of G and its stress kernel: near both walls "
       << e_near << ", far " << e_far << " (tolerance " << tol
       << "; stencils of 6 and 4 nodes from rho = " << t->rho_stencil6() << ", " << t->rho_stencil4() << ")");
  CHECK(e_near <= tol);
  CHECK(e_far <= tol);
}

TEST_CASE("Two walls: the table is cached in HDF5 and read back identically", "[kernels][walls]") {
  const std::string file = (std::filesystem::temp_directory_path() / "bics-test-two-wall-table.h5").string();
  std::filesystem::remove(file);
  kernels::TwoWallTable::Options o;
  o.tol = 1e-4;
  o.cache = file;
  const kernels::TwoWallTable a(2.5, o);
  CHECK(!a.loaded_from_cache());
  CHECK(std::filesystem::exists(file));
  const kernels::TwoWallTable b(2.5, o);
  CHECK(b.loaded_from_cache());
  for (double rho : {0.0, 0.7, 3.1, 20.0}) {
    const auto sa = a.correction(rho, 0.3, -0.9), sb = b.correction(rho, 0.3, -0.9);
    for (int i = 0; i < 5; ++i) CHECK(sa.g[i] == sb.g[i]);
  }
  // another gap or tolerance does not reuse it
  const kernels::TwoWallTable c(3.0, o);
  CHECK(!c.loaded_from_cache());
  std::filesystem::remove(file);
}

TEST_CASE("Two walls: Faxen's third-order coefficient 0.418 from the Laplacian of the regular part",
          "[kernels][walls]") {
  // 1/(drag ratio) = 1 + (3a/4) G'_zz + (a^3/8)(lap_x + lap_y) G'_zz + ... at the mid-plane; with
  // l = 1 the s^3 coefficient of Faxen's formula is (1/4) lap_x G'_zz (the two Laplacians are equal)
  const TwoWallKernel G(2.0);
  const double h = 0.02;
  auto g = [&](const Eigen::Vector3d& x) { return G.tensor(x, Eigen::Vector3d::Zero(), true)(2, 2); };
  double lap = 0;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[a] = h;
    lap += (-(g(2 * d) + g(-2 * d)) + 16 * (g(d) + g(-d)) - 30 * g(Eigen::Vector3d::Zero())) / (12 * h * h);
  }
  INFO("(1/4) lap G'_zz = " << 0.25 * lap);
  CHECK(0.25 * lap == Approx(0.418).epsilon(1e-3));
}

TEST_CASE("Two walls in a periodic box: periodic and symmetric and equal to the direct image sum for a force pair",
          "[kernels][walls]") {
  const double W = 3.0, Ly = 6.0, Lz = 8.0;
  kernels::TwoWallTable::Options o;
  o.tol = 1e-6;
  const TwoWallKernel base(W, o);
  const kernels::PeriodicTwoWall G(base, Ly, Lz);
  const Eigen::Vector3d x(0.4, 0.3, -0.7), y1(-0.5, 1.1, 0.9), y2(0.2, -0.6, 1.4);
  const Eigen::Matrix3d g = G.tensor(x, y1, false);
  CHECK((G.tensor(x + Eigen::Vector3d(0, Ly, 0), y1, false) - g).cwiseAbs().maxCoeff() <
        1e-9 * g.cwiseAbs().maxCoeff());
  CHECK((G.tensor(x + Eigen::Vector3d(0, 0, -2 * Lz), y1, false) - g).cwiseAbs().maxCoeff() <
        1e-9 * g.cwiseAbs().maxCoeff());
  CHECK((G.tensor(y1, x, false).transpose() - g).cwiseAbs().maxCoeff() < 1e-8 * g.cwiseAbs().maxCoeff());
  // opposite forces along the walls at y1 and y2 (no net force) at different heights: their
  // Hele-Shaw dipoles A(x_t, x_s) F do not cancel, so the image sum converges only conditionally.
  // Summed over a disk of images (radius 240, base kernel) it must equal the periodic-pressure
  // value minus the disk's depolarization pi/(Ly Lz) times the net dipole.
  const Eigen::Vector3d F(0.0, 0.6, 0.8);
  const Eigen::Vector3d u = (G.tensor(x, y1, false) - G.tensor(x, y2, false)) * F;
  Eigen::Vector3d direct = Eigen::Vector3d::Zero();
  const double Rb = 240.0;
  for (int m = -int(Rb / Ly) - 1; m <= int(Rb / Ly) + 1; ++m)
    for (int n = -int(Rb / Lz) - 1; n <= int(Rb / Lz) + 1; ++n) {
      const Eigen::Vector3d L(0.0, m * Ly, n * Lz);
      if (L.norm() > Rb) continue;
      direct += (base.tensor(x, y1 + L, false) - base.tensor(x, y2 + L, false)) * F;
    }
  auto A = [&](const Eigen::Vector3d& s) {
    const double xt = x[0] + 0.5 * W, xs = s[0] + 0.5 * W;
    return 12.0 * xt * (W - xt) * xs * (W - xs) / (W * W * W);
  };
  Eigen::Vector3d depol = Eigen::Vector3d::Zero();
  depol.tail<2>() = M_PI / (Ly * Lz) * (A(y1) - A(y2)) * F.tail<2>();
  INFO("periodic " << u.transpose() << ", direct over a disk " << direct.transpose() << ", depolarization "
                   << depol.transpose());
  CHECK((u - depol - direct).norm() < 1e-4 * u.norm());
  CHECK(depol.norm() > 1e-2 * u.norm());  // the convention matters at this level
  // the regular part at a coincident point: the unbounded gap's plus the images, with the same
  // disk-sum relation for the single force's dipole A(x, x) F
  const Eigen::Matrix3d r = G.tensor(x, x, true);
  Eigen::Matrix3d images = base.tensor(x, x, true);
  for (int m = -int(Rb / Ly) - 1; m <= int(Rb / Ly) + 1; ++m)
    for (int n = -int(Rb / Lz) - 1; n <= int(Rb / Lz) + 1; ++n) {
      const Eigen::Vector3d L(0.0, m * Ly, n * Lz);
      if (L.norm() > Rb || (m == 0 && n == 0)) continue;
      images += base.tensor(x, x + L, false);
    }
  images.block<2, 2>(1, 1) += M_PI / (Ly * Lz) * A(x) * Eigen::Matrix2d::Identity();
  INFO("regular part, periodic\n" << r << "\nfrom the images\n" << images);
  CHECK((r - images).cwiseAbs().maxCoeff() < 1e-4 * r.cwiseAbs().maxCoeff());
}

TEST_CASE("Two walls in a periodic box: the tabulated lattice sum and the image split match the direct sums",
          "[kernels][walls]") {
  const double W = 2.9, Ly = 18.0, Lz = 25.0;
  kernels::TwoWallTable::Options o;
  o.tol = 1e-6;
  const TwoWallKernel base(W, o);
  const kernels::PeriodicTwoWall G(base, Ly, Lz);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  // the lattice sum without its central term, interpolated over the box and a margin of 3
  double err = 0, big = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector2d rho(U(gen) * (0.5 * Ly + 3.0), U(gen) * (0.5 * Lz + 3.0));
    const Eigen::Matrix2d d = G.dipole_lattice(rho, true);
    err = std::max(err, (G.dipole_lattice_excluding_central(rho) - d).cwiseAbs().maxCoeff());
    big = std::max(big, d.cwiseAbs().maxCoeff());
  }
  INFO("lattice table: max error " << err << " of max " << big);
  CHECK(err < 1e-8 * big);
  // G_per against the same images summed with the base kernel (all within rho_c) plus the
  // Hele-Shaw lattice sum of the others, at the kernel's tolerance
  auto A = [&](double xt, double xs) {
    xt += 0.5 * W, xs += 0.5 * W;
    return 12.0 * xt * (W - xt) * xs * (W - xs) / (W * W * W);
  };
  double e = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d x(0.45 * W * U(gen), 0.5 * Ly * U(gen), 0.5 * Lz * U(gen));
    const Eigen::Vector3d y(0.45 * W * U(gen), 0.5 * Ly * U(gen), 0.5 * Lz * U(gen));
    const Eigen::Vector2d rho(x[1] - y[1], x[2] - y[2]);
    Eigen::Matrix3d ref = Eigen::Matrix3d::Zero();
    Eigen::Matrix2d far = G.dipole_lattice(rho, false);
    for (int m = -3; m <= 3; ++m)
      for (int n = -3; n <= 3; ++n) {
        const Eigen::Vector2d r = rho - Eigen::Vector2d(m * Ly, n * Lz);
        if (r.norm() >= G.rho_c()) continue;
        ref += base.tensor(x, y + Eigen::Vector3d(0.0, m * Ly, n * Lz), false);
        far -= (2.0 * r * r.transpose() / r.squaredNorm() - Eigen::Matrix2d::Identity()) / r.squaredNorm();
      }
    ref.block<2, 2>(1, 1) += A(x[0], y[0]) * far;
    e = std::max(e, (G.tensor(x, y, false) - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff());
  }
  INFO("periodic tensor against the image sum: max relative error " << e);
  CHECK(e < 1e-6);
}

TEST_CASE("Two walls in a periodic box: the stress kernel is the derivative of G, divergence-free, periodic",
          "[kernels][walls][slow]") {
  const double W = 3.0, Ly = 9.0, Lz = 16.0;
  kernels::TwoWallTable::Options o;
  o.tol = 1e-8;
  const TwoWallKernel base(W, o);
  const kernels::PeriodicTwoWall G(base, Ly, Lz);
  // the lattice sums from the table against the direct ones, f3 included
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double e3 = 0, m3 = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d rho(U(gen) * 0.5 * Ly, U(gen) * 0.5 * Lz);
    const auto a = G.lattice_sums_excluding_central(rho), b = G.lattice_sums(rho, true);
    e3 = std::max({e3, std::abs(a.f1 - b.f1), std::abs(a.f3 - b.f3)});
    m3 = std::max({m3, std::abs(b.f1), std::abs(b.f3)});
  }
  INFO("lattice table f1, f3: max error " << e3 << " of " << m3);
  CHECK(e3 < 1e-8 * m3);
  const double h = 1e-4;
  for (const auto& [y, x] : {std::pair<Eigen::Vector3d, Eigen::Vector3d>{{0.4, 0.3, -0.7}, {-0.5, 1.1, 0.9}},
                             {{-1.2, 3.9, 6.5}, {0.6, -0.4, -1.0}},
                             {{0.1, -4.0, 7.7}, {1.3, 3.0, -7.5}}}) {
    const auto T = G.periodic_stress(y, x);
    double scale = 0;
    for (int i = 0; i < 3; ++i) scale = std::max(scale, T[i].cwiseAbs().maxCoeff());
    // velocity gradients by central differences of the periodic part of G (target y)
    std::array<Eigen::Matrix3d, 3> dG;
    for (int m = 0; m < 3; ++m) {
      const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(m);
      dG[m] = (G.periodic_part(y + d, x) - G.periodic_part(y - d, x)) / (2 * h);
    }
    double egrad = 0, epress = 0, ediv = 0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          if (j != k) egrad = std::max(egrad, std::abs(T[i](j, k) - dG[k](j, i) - dG[j](k, i)));
      // the pressure, read off each diagonal entry, must be one number
      const double p0 = 2 * dG[0](0, i) - T[i](0, 0);
      for (int j = 1; j < 3; ++j) epress = std::max(epress, std::abs(2 * dG[j](j, i) - T[i](j, j) - p0));
    }
    // momentum balance of the image flows: d/dy_k T_ijk = 0
    std::array<std::array<Eigen::Matrix3d, 3>, 3> Tp, Tm;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(k);
      Tp[k] = G.periodic_stress(y + d, x), Tm[k] = G.periodic_stress(y - d, x);
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double div = 0;
        for (int k = 0; k < 3; ++k) div += (Tp[k][i](j, k) - Tm[k][i](j, k)) / (2 * h);
        ediv = std::max(ediv, std::abs(div));
      }
    // periodic in the stress point, and the full kernel is the base kernel plus this part
    const auto Ts = G.periodic_stress(y + Eigen::Vector3d(0.0, -Ly, 2 * Lz), x);
    const auto Tf = G.stress(y, x, false), Tb = base.stress(y, x, false);
    double eper = 0, esum = 0;
    for (int i = 0; i < 3; ++i) {
      const auto Tn = base.stress(y + Eigen::Vector3d(0.0, -Ly, 2 * Lz), x, false);
      eper = std::max(eper, (Ts[i] + Tn[i] - Tf[i]).cwiseAbs().maxCoeff());
      esum = std::max(esum, (Tf[i] - Tb[i] - T[i]).cwiseAbs().maxCoeff());
    }
    INFO("y = " << y.transpose() << ", x = " << x.transpose() << ": scale " << scale << ", gradient " << egrad
                << ", pressure " << epress << ", divergence " << ediv << ", periodicity " << eper << ", sum " << esum);
    CHECK(egrad < 1e-6 * scale);
    CHECK(epress < 1e-6 * scale);
    CHECK(ediv < 1e-5 * scale);
    CHECK(eper < 1e-7 * scale);
    CHECK(esum < 1e-12 * scale);
  }
}
