// Blake's one-wall Green's function against exact properties (oracles.md "One wall", "Exact identities").
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "bics/kernels/blake.hpp"

using namespace bics;
using kernels::blake_tensor;

namespace {
Eigen::Matrix3d S(const Eigen::Vector3d& r) {
  const double d = r.norm();
  return Eigen::Matrix3d::Identity() / d + r * r.transpose() / (d * d * d);
}
}  // namespace

TEST_CASE("Blake: zero on the wall, symmetric, divergence-free, free space far from the wall", "[kernels]") {
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> U(-1.0, 1.0), H(0.1, 2.0);
  for (int side : {1, -1}) {
    const double xw = 0.3;
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d y(xw + side * H(gen), U(gen), U(gen)), x(xw + side * H(gen), U(gen), U(gen));
      const Eigen::Vector3d on_wall(xw, U(gen), U(gen));
      CHECK(blake_tensor(on_wall, y, xw, side, false).cwiseAbs().maxCoeff() < 1e-13);
      CHECK((blake_tensor(x, y, xw, side, false) - blake_tensor(y, x, xw, side, false).transpose()).cwiseAbs().maxCoeff() < 1e-12);
      // div_x G = 0 (fourth-order central differences, h = 1e-3)
      const double e = 1e-3;
      Eigen::Vector3d div = Eigen::Vector3d::Zero();
      for (int a = 0; a < 3; ++a) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[a] = e;
        const Eigen::Matrix3d g = (8.0 * (blake_tensor(x + d, y, xw, side, false) - blake_tensor(x - d, y, xw, side, false)) -
                                   (blake_tensor(x + 2 * d, y, xw, side, false) - blake_tensor(x - 2 * d, y, xw, side, false))) /
                                  (12.0 * e);
        div += g.row(a).transpose();  // d G_aj/dx_a
      }
      CHECK(div.norm() < 1e-7);
    }
  }
  // a wall 1e4 away: G -> S
  const Eigen::Vector3d x(1e4 + 0.5, 0.2, -0.1), y(1e4, 0.0, 0.3);
  CHECK((blake_tensor(x, y, 0.0, 1, false) - S(x - y)).cwiseAbs().maxCoeff() < 1e-3);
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
