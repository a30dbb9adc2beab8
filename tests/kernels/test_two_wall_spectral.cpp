// The periodic two-wall smooth part by the Ewald-type split (kernels/two_wall_spectral.hpp) against
// the tabulated evaluator (TwoWallKernel's smooth part plus PeriodicTwoWall's other images, itself
// within 1.5e-10 of the images summed with the base kernel), and its pieces against closed forms.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "bics/kernels/two_wall.hpp"
#include "bics/kernels/two_wall_spectral.hpp"

using namespace bics::kernels;
using Eigen::Matrix3d;
using Eigen::Vector3d;

TEST_CASE("Two-wall spectral: the screened transforms tend to the unscreened closed forms", "[kernels][spectral]") {
  // a tiny minimum image distance makes xi large (about 200): then D^F^ = S^ + both Blake images
  const double W = 3.0;
  TwoWallSpectral::Options o;
  o.tol = 1e-8;
  o.min_image_distance = 0.02;
  const TwoWallSpectral sp(W, 18, 36, o);
  for (double k : {0.7, 2.0}) {
    const double xt = 0.4, xs = -0.9, d = xt - xs;
    const auto m = sp.screened_images(k, xt, xs);
    const double e = std::exp(-k * d);
    double nn = 2 * M_PI * (1 + k * d) * e / k, tt = 4 * M_PI * e / k;  // the Stokeslet's transform
    for (auto [h, x] : {std::pair{xs + 0.5 * W, xt + 0.5 * W}, std::pair{0.5 * W - xs, 0.5 * W - xt}}) {
      const double ea = std::exp(-k * h), e1 = std::exp(-k * x);  // Blake's image (lower_wall_image)
      nn += (-2 * M_PI * (1 + k * h) * ea / k - 2 * M_PI * (1 + 2 * k * h) * ea * x) * e1;
      tt += -4 * M_PI / k * ea * e1;
    }
    INFO("k = " << k);
    CHECK(std::abs(m.nn - nn) < 1e-9 * std::abs(nn));
    CHECK(std::abs(m.tt - tt) < 1e-9 * std::abs(tt));
  }
}

TEST_CASE("Two-wall spectral: the periodic smooth part against the tabulated evaluator", "[kernels][spectral][slow]") {
  // pairs anywhere in the box, with a point within 0.01 W of a wall, with both near walls, and
  // across the box's boundary (the source's image nearest the target given); the tabulated
  // evaluator at 1e-10
  const double W = 3.0, Ly = 18.0, Lz = 36.0;
  TwoWallTable::Options to;
  to.tol = 1e-10;
  const TwoWallKernel base(W, to);
  const PeriodicTwoWall per(base, Ly, Lz);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1), wall(0.49, 0.5);
  std::vector<std::pair<Vector3d, Vector3d>> pairs;
  for (int n = 0; n < 16; ++n) {
    Vector3d x(0.49 * W * u(rng), 6 * u(rng), 8 * u(rng)), y(0.49 * W * u(rng), 6 * u(rng), 8 * u(rng));
    if (n % 4 == 1) x[0] = (u(rng) < 0 ? -1 : 1) * wall(rng) * W;
    if (n % 4 == 2) x[0] = -wall(rng) * W, y[0] = (n % 8 == 2 ? -1 : 1) * wall(rng) * W;
    if (n % 4 == 3) x[2] = 17.5, y[2] = -17.0, y[1] = x[1] + 3 * u(rng);  // 1.5 apart across z = +-18
    if (n % 4 == 3) y[2] += Lz;                                           // the nearest image
    pairs.emplace_back(x, y);
  }
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    TwoWallSpectral::Options so;
    so.tol = tol;
    const TwoWallSpectral sp(W, Ly, Lz, so);
    double worst = 0;
    for (const auto& [x, y] : pairs) {
      const Matrix3d ref = base.smooth_tensor(x, y) + per.periodic_part(x, y);
      const Matrix3d got = sp.smooth_tensor(x, y);
      // relative to the whole periodic kernel's size at this pair (G_per itself, which vanishes on
      // the walls; its smooth part is what the table's tolerance refers to as well)
      worst = std::max(worst, (got - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff());
    }
    INFO("tol " << tol << ": xi " << sp.xi() << ", k_max " << sp.k_max() << ", " << sp.modes() << " modes");
    CHECK(worst <= tol);
    CHECK(worst > 1e-4 * tol);  // the truncation is what sets the error, not round-off
  }
}

TEST_CASE("Two-wall spectral: periodic and reciprocal", "[kernels][spectral]") {
  TwoWallSpectral::Options so;
  so.tol = 1e-8;
  const double W = 2.9, Ly = 18.0, Lz = 25.0;
  const TwoWallSpectral sp(W, Ly, Lz, so);
  const Vector3d x(0.4, 0.3, -0.7), y(-1.2, 1.1, 0.9);
  const Matrix3d h = sp.far_tensor(x, y);
  const double s = h.cwiseAbs().maxCoeff();
  CHECK((sp.far_tensor(x + Vector3d(0, Ly, 0), y) - h).cwiseAbs().maxCoeff() < 1e-13 * s);
  CHECK((sp.far_tensor(x, y + Vector3d(0, 0, -2 * Lz)) - h).cwiseAbs().maxCoeff() < 1e-13 * s);
  // G_per - D is reciprocal (H and D^F alone need not be: the smeared source dipole of the image)
  const Matrix3d g = sp.smooth_tensor(x, y);
  CHECK((sp.smooth_tensor(y, x).transpose() - g).cwiseAbs().maxCoeff() < 1e-12 * g.cwiseAbs().maxCoeff());
}

TEST_CASE("Two-wall spectral: the fast sum over many points against the pairs' direct sums",
          "[kernels][spectral][slow]") {
  // two clusters like two cells 5.6 R apart along the flow, one near a wall; the sum of the
  // per-pair smooth part (mode by mode) as the reference
  const double W = 3.0, Ly = 18.0, Lz = 36.0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 24;
  Points p(n, 3), q(n, 3);
  for (int i = 0; i < n; ++i) {
    const double cz = i < n / 2 ? -2.8 : 2.8, cx = i < n / 2 ? 0.3 : -0.45;  // within 0.05 R of a wall
    Vector3d d(u(rng), u(rng), u(rng));
    d *= 0.95 / std::max(1.0, d.norm());
    p.row(i) = Vector3d(cx + d[0], d[1], cz + d[2]).transpose();
    q.row(i) = Vector3d(u(rng), u(rng), u(rng)).transpose();
  }
  // the paper's capsule box at two tolerances, and its red-cell box 12 x 27, whose nearer images
  // (as the solver sets it up: d = 6 - 2.6) make xi larger
  struct Case {
    double tol, Ly, Lz, d;
  };
  for (const Case& cs : {Case{1e-6, Ly, Lz, 0.0}, Case{1e-8, Ly, Lz, 0.0}, Case{1e-6, 12.0, 27.0, 3.4}}) {
    const double tol = cs.tol;
    TwoWallSpectral::Options o;
    o.tol = tol;
    o.min_image_distance = cs.d;
    const TwoWallSpectral sp(W, cs.Ly, cs.Lz, o);
    Points ref = Points::Zero(n, 3);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        ref.row(i) += (sp.smooth_tensor(p.row(i).transpose(), p.row(j).transpose()) * q.row(j).transpose()).transpose();
    const TwoWallSpectralSum sum(sp, tol);
    Points got = Points::Zero(n, 3);
    sum.add_periodic(p, p, q, got);
    sum.subtract_near(p, p, q, got);
    const double err = (got - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
    INFO("tol " << tol << ": " << sum.nodes() << " nodes, grid " << sum.grid_y() << " x " << sum.grid_z() << ", setup "
                << sum.setup_seconds() << " s, error " << err);
    CHECK(err <= tol);
  }
}
