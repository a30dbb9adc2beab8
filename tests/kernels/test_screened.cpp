// Hasimoto's split of the Stokeslet and of Blake's image system (include/bics/kernels/screened.hpp):
// the far part tends to the unscreened kernel as the screening length goes to zero, the remainder
// decays like a Gaussian, the far part is finite and smooth at coincident points, divergence-free,
// and the series and closed forms of the radial coefficients agree where they meet.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "bics/kernels/blake.hpp"
#include "bics/kernels/screened.hpp"

using namespace bics::kernels;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {
Matrix3d stokeslet(const Vector3d& r) {
  const double n = r.norm();
  return Matrix3d::Identity() / n + r * r.transpose() / (n * n * n);
}
double rel(const Matrix3d& a, const Matrix3d& b) { return (a - b).norm() / b.norm(); }
}  // namespace

TEST_CASE("Hasimoto split: the far part is the kernel itself far from the singularity", "[kernels][screened]") {
  const Vector3d r(0.7, -0.4, 0.9);
  CHECK(rel(stokeslet_far(r, 20.0), stokeslet(r)) < 1e-14);
  // Blake's image of a wall at x = -1.5 (fluid above) and of one at x = 1.5 (fluid below)
  const Vector3d y(-1.2, 0.3, -0.2), x(0.4, -0.5, 0.6);
  for (int side : {1, -1}) {
    const double wall = -1.5 * side;
    CHECK(rel(blake_image_far(x, y, wall, side, 20.0), blake_tensor(x, y, wall, side, true)) < 1e-13);
  }
}

TEST_CASE("Hasimoto split: the remainder decays like exp(-xi^2 r^2)", "[kernels][screened]") {
  const double xi = 1.3;
  for (double d : {2.0, 3.0, 4.0}) {
    const Vector3d r = d / xi * Vector3d(0.6, 0.0, 0.8);
    const double rem = (stokeslet(r) - stokeslet_far(r, xi)).norm() / stokeslet(r).norm();
    INFO("xi r = " << d);
    CHECK(rem < 4.0 * d * d * std::exp(-d * d));
    CHECK(rem > 1e-3 * std::exp(-d * d));
  }
  // the image: its far part leaves the image singularity's own Gaussian remainder
  const Vector3d y(-1.0, 0.2, 0.1), x(-0.9, 0.2 + 3.5 / xi, 0.1);  // R about 3.5/xi from the mirror point
  const Matrix3d B = blake_tensor(x, y, -1.5, 1, true);
  CHECK((B - blake_image_far(x, y, -1.5, 1, xi)).norm() / B.norm() < 1e-4);
}

TEST_CASE("Hasimoto split: the far part is smooth at coincident points", "[kernels][screened]") {
  const double xi = 0.8;
  CHECK((stokeslet_far(Vector3d::Zero(), xi) - 4.0 * xi / std::sqrt(M_PI) * Matrix3d::Identity()).norm() < 1e-15);
  // the radial coefficients (in units of xi, xi^3, xi^5) against 40-digit values, on both sides
  // of the switch from series to closed form at xi r = 0.5
  struct Ref {
    double u, c[6];
  };
  const Ref refs[] = {{0.05,
                       {1.1274395559403325, -0.7511254057253153, 0.90109292956301379, 3.3804408543066841,
                        -3.753374296302669, 6.3044328288301043}},
                      {0.3,
                       {1.0954225315304248, -0.71290691012735232, 0.84665456826812055, 3.2221059726798126,
                        -3.4883356394926307, 5.8183527750120933}},
                      {0.49,
                       {1.0442209412010675, -0.6526247710446037, 0.76144458886836613, 2.9759676160753933,
                        -3.0803010094357238, 5.0729921124297651}},
                      {0.51,
                       {1.0377325879238636, -0.64506359573906674, 0.75081773884250501, 2.9454167225198595,
                        -3.0300302848223981, 4.9814416643735393}},
                      {1.0,
                       {0.84270079294971487, -0.42759329552912017, 0.45256489174617109, 2.1005090833200244,
                        -1.6854015858994297, 2.565559773174721}},
                      {2.5,
                       {0.39983721919302202, -0.063625429594027089, 0.029843155251420136, 0.80185272261639674,
                        -0.1316074276487596, 0.06839944742425111}}};
  for (const Ref& ref : refs) {
    const ScreenedRadial c = hasimoto_radial(ref.u / xi, xi);
    const double got[6] = {c.c1chi / xi, c.c2chi / std::pow(xi, 3), c.c3chi / std::pow(xi, 5),
                           c.psi / xi,   c.c1psi / std::pow(xi, 3), c.c2psi / std::pow(xi, 5)};
    INFO("xi r = " << ref.u);
    for (int k = 0; k < 6; ++k) CHECK(std::abs(got[k] - ref.c[k]) < 1e-13 * std::abs(ref.c[k]) + 1e-15);
  }
  // a source on the wall: the far image is finite there (the mirror point coincides with the source)
  const Vector3d y(-1.5, 0.0, 0.0);
  CHECK(blake_image_far(y, y, -1.5, 1, xi).allFinite());
}

TEST_CASE("Hasimoto split: the far Stokeslet is divergence-free, the far image has its smeared source",
          "[kernels][screened]") {
  // div S^F = 0; Blake's image carries a potential (source) dipole, whose smeared form has the
  // divergence of its smeared source: div_j B^F = 8 pi h^2 M_j d_j g_H(R), g_H = g (5/2 - xi^2 R^2),
  // g = (xi/sqrt(pi))^3 exp(-xi^2 R^2), R = x - y* (y* the mirror point), M = -1 normal to the wall
  const double xi = 1.1, d = 1e-4, wall = -1.5;
  const Vector3d y(-1.1, 0.1, -0.3), ystar(2 * wall - y[0], y[1], y[2]);
  const double h = y[0] - wall;
  for (const Vector3d& x :
       {Vector3d(-0.8, 0.3, 0.2), Vector3d(-1.05, 0.12, -0.28), Vector3d(-1.4, -0.2, 0.1), Vector3d(0.9, -1.0, 1.4)}) {
    const Vector3d R = x - ystar;
    const double g = std::pow(xi / std::sqrt(M_PI), 3) * std::exp(-xi * xi * R.squaredNorm());
    for (int j = 0; j < 3; ++j) {
      double divS = 0.0, divB = 0.0;
      for (int i = 0; i < 3; ++i) {
        const Vector3d e = d * Vector3d::Unit(i);
        divS += (stokeslet_far(x + e - y, xi)(i, j) - stokeslet_far(x - e - y, xi)(i, j)) / (2 * d);
        divB += (blake_image_far(x + e, y, wall, 1, xi)(i, j) - blake_image_far(x - e, y, wall, 1, xi)(i, j)) / (2 * d);
      }
      const double Mj = j == 0 ? -1.0 : 1.0;
      const double expect = 8 * M_PI * h * h * Mj * (-2 * xi * xi * g * R[j] * (3.5 - xi * xi * R.squaredNorm()));
      INFO("x = " << x.transpose() << ", j = " << j);
      CHECK(std::abs(divS) < 1e-7);
      CHECK(std::abs(divB - expect) < 1e-7);
    }
  }
}

TEST_CASE("Hasimoto split: the radial coefficients match 40-digit values", "[kernels][screened]") {
  // just above xi r = 0.5, where the series stops and the closed forms cancel from terms 50 times
  // larger (in units of xi, xi^3, xi^5)
  const double xi = 0.7, u = 0.51, ref[6] = {1.0377325879238636, -0.64506359573906674, 0.75081773884250501,
                                             2.9454167225198595, -3.0300302848223981,  4.9814416643735393};
  const ScreenedRadial t = hasimoto_radial(u / xi, xi);
  const double got[6] = {t.c1chi / xi, t.c2chi / std::pow(xi, 3), t.c3chi / std::pow(xi, 5),
                         t.psi / xi,   t.c1psi / std::pow(xi, 3), t.c2psi / std::pow(xi, 5)};
  for (int k = 0; k < 6; ++k) CHECK(std::abs(got[k] - ref[k]) < 2e-13 * std::abs(ref[k]));
}

TEST_CASE("Hasimoto split: the two-wall pair sum from the lane table matches the closed forms", "[kernels][screened]") {
  // D^F of the Stokeslet and both walls' images (walls at -W/2, W/2), summed over sources from
  // coincident with the target to beyond the table's end (xi r = 6), sources within 1e-3 of a wall;
  // relative to each pair's tensor (the closed forms hold some 1e-13 themselves near xi r = 0.5)
  const double W = 3.0, xi = 0.8;
  std::vector<double> y[3], q[3];
  const Vector3d x(0.4, -0.3, 0.2);
  for (int j = 0; j < 400; ++j) {
    const double s = 0.37 * j, a = 0.61 * j;
    Vector3d yj(std::clamp(1.5 * std::sin(s), -1.499, 1.499), 9.0 * std::sin(a) * (j % 3) / 2.0,
                0.05 * j * std::cos(a));
    if (j == 0) yj = x;
    for (int c = 0; c < 3; ++c) y[c].push_back(yj[c]), q[c].push_back(std::cos(1.3 * j + c));
  }
  const double* ys[3] = {y[0].data(), y[1].data(), y[2].data()};
  const double* qs[3] = {q[0].data(), q[1].data(), q[2].data()};
  double worst = 0.0;
  for (std::size_t j = 0; j < y[0].size(); ++j) {
    const Vector3d yj(y[0][j], y[1][j], y[2][j]), qj(q[0][j], q[1][j], q[2][j]);
    const Matrix3d D =
        stokeslet_far(x - yj, xi) + blake_image_far(x, yj, -0.5 * W, 1, xi) + blake_image_far(x, yj, 0.5 * W, -1, xi);
    const Vector3d want = D * qj;
    double got[3] = {0.0, 0.0, 0.0};
    const double* y1[3] = {ys[0] + j, ys[1] + j, ys[2] + j};
    const double* q1[3] = {qs[0] + j, qs[1] + j, qs[2] + j};
    add_two_wall_far(x.data(), y1, q1, 1, W, xi, got);
    worst = std::max(worst, (Vector3d(got[0], got[1], got[2]) - want).norm() / (D.norm() * qj.norm()));
  }
  INFO("worst relative difference " << worst);
  CHECK(worst < 1e-12);
  // the sum over all sources is the sum of the single ones
  double all[3] = {0.0, 0.0, 0.0}, one[3] = {0.0, 0.0, 0.0};
  add_two_wall_far(x.data(), ys, qs, y[0].size(), W, xi, all);
  for (std::size_t j = 0; j < y[0].size(); ++j) {
    const double* y1[3] = {ys[0] + j, ys[1] + j, ys[2] + j};
    const double* q1[3] = {qs[0] + j, qs[1] + j, qs[2] + j};
    add_two_wall_far(x.data(), y1, q1, 1, W, xi, one);
  }
  for (int c = 0; c < 3; ++c) CHECK(std::abs(all[c] - one[c]) < 1e-12 * (std::abs(one[c]) + 1.0));
}
