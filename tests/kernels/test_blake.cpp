// Blake's one-wall Green's function against exact properties (docs/theory.md section 10).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "bics/kernels/blake.hpp"
#include "bics/sh/transform.hpp"
#include "support/stokeslet.hpp"

using namespace bics;
using kernels::blake_tensor;

TEST_CASE("Blake: zero on the wall, symmetric, divergence-free, free space far from the wall", "[kernels]") {
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> U(-1.0, 1.0), H(0.1, 2.0);
  for (int side : {1, -1}) {
    const double xw = 0.3;
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d y(xw + side * H(gen), U(gen), U(gen)), x(xw + side * H(gen), U(gen), U(gen));
      const Eigen::Vector3d on_wall(xw, U(gen), U(gen));
      CHECK(blake_tensor(on_wall, y, xw, side, false).cwiseAbs().maxCoeff() < 1e-13);
      CHECK((blake_tensor(x, y, xw, side, false) - blake_tensor(y, x, xw, side, false).transpose())
                .cwiseAbs()
                .maxCoeff() < 1e-12);
      // div_x G = 0 (fourth-order central differences, h = 1e-3)
      const double e = 1e-3;
      Eigen::Vector3d div = Eigen::Vector3d::Zero();
      for (int a = 0; a < 3; ++a) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[a] = e;
        const Eigen::Matrix3d g =
            (8.0 * (blake_tensor(x + d, y, xw, side, false) - blake_tensor(x - d, y, xw, side, false)) -
             (blake_tensor(x + 2 * d, y, xw, side, false) - blake_tensor(x - 2 * d, y, xw, side, false))) /
            (12.0 * e);
        div += g.row(a).transpose();  // d G_aj/dx_a
      }
      CHECK(div.norm() < 1e-7);
    }
  }
  // a wall 1e4 away: G -> S
  const Eigen::Vector3d x(1e4 + 0.5, 0.2, -0.1), y(1e4, 0.0, 0.3);
  CHECK((blake_tensor(x, y, 0.0, 1, false) - test::stokeslet(x - y)).cwiseAbs().maxCoeff() < 1e-3);
}

TEST_CASE("Blake: regular part at the source is -3/(4h) along the wall and -3/(2h) normal to it", "[kernels]") {
  for (double h : {0.5, 1.0, 3.0}) {
    const Eigen::Vector3d y(h, 0.4, -0.2);
    const Eigen::Matrix3d R = blake_tensor(y, y, 0.0, 1, true);
    CHECK(R(0, 0) == Approx(-3.0 / (2 * h)).epsilon(1e-13));  // normal (x)
    CHECK(R(1, 1) == Approx(-3.0 / (4 * h)).epsilon(1e-13));
    CHECK(R(2, 2) == Approx(-3.0 / (4 * h)).epsilon(1e-13));
    CHECK(std::abs(R(0, 1)) + std::abs(R(0, 2)) + std::abs(R(1, 2)) + std::abs(R(1, 0)) < 1e-14);
  }
}

TEST_CASE("Blake: Stokes equations lap G = grad P, and the stress tensor's free-space limit", "[kernels]") {
  using kernels::blake_pressure;
  using kernels::blake_stress;
  std::mt19937 gen(4);
  std::uniform_real_distribution<double> U(-1.0, 1.0), H(0.4, 1.5);
  for (int side : {1, -1}) {
    for (int k = 0; k < 10; ++k) {
      const Eigen::Vector3d y(side * H(gen), U(gen), U(gen)), x(side * H(gen) + side * 0.8, U(gen), U(gen));
      const double e = 1e-2;
      Eigen::Matrix3d lap = Eigen::Matrix3d::Zero(), gradP = Eigen::Matrix3d::Zero();  // (i, j)
      for (int a = 0; a < 3; ++a) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[a] = e;
        auto G = [&](const Eigen::Vector3d& z) { return blake_tensor(z, y, 0.0, side, false); };
        auto P = [&](const Eigen::Vector3d& z) { return blake_pressure(z, y, 0.0, side, false); };
        lap += (-G(x + 2 * d) + 16 * G(x + d) - 30 * G(x) + 16 * G(x - d) - G(x - 2 * d)) / (12 * e * e);
        gradP.row(a) = ((8 * (P(x + d) - P(x - d)) - (P(x + 2 * d) - P(x - 2 * d))) / (12 * e)).transpose();
      }
      CHECK((lap - gradP).cwiseAbs().maxCoeff() < 1e-5 * (1 + gradP.cwiseAbs().maxCoeff()));
    }
  }
  // far from the wall the stress is the free-space stresslet -6 rhat_i rhat_j rhat_k/|rhat|^5, rhat = y - x
  const Eigen::Vector3d x(1e4, 0.1, 0.2), y(1e4 + 0.3, -0.4, 0.5), rh = y - x;
  const auto T = kernels::blake_stress(y, x, 0.0, 1, false);
  double err = 0, scale = 6 / std::pow(rh.norm(), 2);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        err = std::max(err, std::abs(T[i](j, k) + 6 * rh[i] * rh[j] * rh[k] / std::pow(rh.norm(), 5)));
  CHECK(err < 1e-3 * scale);
}

TEST_CASE("Blake: the regular stress integrates to zero over a closed surface (no sources inside)", "[kernels]") {
  // int T_reg(y, x) . n dS_y = 0 over a sphere next to the wall, for a target inside or outside it:
  // the image flow is a regular Stokes flow there, so its traction has no net force
  const int p = 16;
  const double a = 0.7;
  const Eigen::Vector3d c(1.0, 0.0, 0.0);
  sh::ShTransform tr(p);
  double worst = 0;
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(1.2, 0.1, 0.0), Eigen::Vector3d(2.5, 0.0, 0.3)}) {
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();  // (i, j) = int T_ijk n_k dS
    for (int i = 0; i < tr.grid().nlat(); ++i)
      for (int k = 0; k < tr.grid().nlon(); ++k) {
        const double t = tr.grid().theta(i), f = tr.grid().phi(k);
        const Eigen::Vector3d n(std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), std::cos(t)), y = c + a * n;
        const auto T = kernels::blake_stress(y, x, 0.0, 1, true);
        for (int ii = 0; ii < 3; ++ii) sum.row(ii) += tr.grid().weights()(i, k) * a * a * (T[ii] * n).transpose();
      }
    worst = std::max(worst, sum.cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-10);
}

TEST_CASE("Blake: the value-only scalars equal those of the general image system", "[kernels]") {
  // blake_image_scalars without derivatives has the image system written out for its geometry;
  // with derivatives it evaluates the general one (dual numbers): the values must agree
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    const int side = i % 2 ? 1 : -1;
    const double wall = -0.7 * side, rho = 3.0 * u(gen);
    const double xt = wall + side * (0.01 + 2.0 * u(gen)), xs = wall + side * (0.01 + 2.0 * u(gen));
    const kernels::WallScalars a = kernels::blake_image_scalars(rho, xt, xs, wall, side, false);
    const kernels::WallScalars b = kernels::blake_image_scalars(rho, xt, xs, wall, side, true);
    double m = 0, d = 0;
    for (int c = 0; c < 5; ++c) m = std::max(m, std::abs(b.g[c])), d = std::max(d, std::abs(a.g[c] - b.g[c]));
    for (int c = 0; c < 2; ++c) m = std::max(m, std::abs(b.p[c])), d = std::max(d, std::abs(a.p[c] - b.p[c]));
    worst = std::max(worst, d / m);
  }
  INFO("largest relative difference " << worst);
  CHECK(worst < 1e-13);
}

TEST_CASE("Blake: the Cartesian image sum equals the image tensors applied to the loads", "[kernels]") {
  // add_blake_image_stokeslets (both walls of a gap, the two-wall kernel's image part) against
  // blake_tensor's regular part summed over sources, for targets and sources anywhere in the gap
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double W = 2.9, wall_x[2] = {-0.5 * W, 0.5 * W};
  const int side[2] = {1, -1};
  kernels::Points x(40, 3), y(60, 3), q(60, 3);
  for (int i = 0; i < 40; ++i) x.row(i) << 0.499 * W * u(gen), 3.0 * u(gen), 3.0 * u(gen);
  for (int i = 0; i < 60; ++i)
    y.row(i) << 0.499 * W * u(gen), 3.0 * u(gen), 3.0 * u(gen), q.row(i) << u(gen), u(gen), u(gen);
  kernels::Points fast = kernels::Points::Zero(40, 3), ref = kernels::Points::Zero(40, 3);
  kernels::add_blake_image_stokeslets(x, y, q, fast, wall_x, side, 2);
  for (int t = 0; t < 40; ++t)
    for (int s = 0; s < 60; ++s)
      for (int w = 0; w < 2; ++w)
        ref.row(t) +=
            (blake_tensor(x.row(t).transpose(), y.row(s).transpose(), wall_x[w], side[w], true) * q.row(s).transpose())
                .transpose();
  const double err = (fast - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
  INFO("largest difference relative to the largest velocity " << err);
  CHECK(err < 1e-13);
}
