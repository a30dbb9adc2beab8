// The flow at points (solver/probe.hpp) against the exact disturbance of a free rigid sphere in
// shear (Batchelor & Green 1972), u = u_inf - (R^5/r^5) E.x + (5/2) (x.E.x) x (R^5/r^7 - R^3/r^5),
// and its Laplacian; near the sphere (the probe spheres within the near-singular zone), away from it,
// and the sphere mean against Faxen's u + r^2/6 lap u.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "bics/solver/probe.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;

namespace {
// the exact flow past a free rigid sphere of radius a at the origin in u_inf = x e_z
Eigen::Vector3d sphere_in_shear(const Eigen::Vector3d& x, double a) {
  Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
  E(0, 2) = E(2, 0) = 0.5;
  const double r = x.norm(), xEx = x.dot(E * x);
  return Eigen::Vector3d(0, 0, x[0]) - std::pow(a / r, 5) * E * x +
         2.5 * xEx * x * (std::pow(a, 5) / std::pow(r, 7) - std::pow(a, 3) / std::pow(r, 5));
}

// its Laplacian by central differences of the closed form (step h, error O(h^2))
Eigen::Vector3d laplacian(const Eigen::Vector3d& x, double a, double h) {
  Eigen::Vector3d l = -6.0 * sphere_in_shear(x, a);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(k);
    l += sphere_in_shear(x + e, a) + sphere_in_shear(x - e, a);
  }
  return l / (h * h);
}

// a free-space velocity solver of order p on one rank (grids of order 2p)
solver::Discretization discretization(int p) {
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  return d;
}
struct FreeSpace {
  kernels::FreeSpaceKernel kernel;
  solver::VelocitySolver solver;
  explicit FreeSpace(int p) : solver(kernel, {1.0}, discretization(p), PETSC_COMM_SELF) {}
};
}  // namespace

TEST_CASE("Probes: the flow past a free rigid sphere in shear, its Laplacian and Faxen's mean", "[solver]") {
  const int p = 12;
  FreeSpace fs(p);
  solver::VelocitySolver& vs = fs.solver;
  const sh::ShVector x = surface::shapes::sphere(p, 1.0);
  const sh::ShVector zero{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
  // probes whose spheres stay 0.4 ... 3 from the sphere (two of them overlapping), and one 0.15 from
  // it (near-singular targets: their accuracy is the near-singular quadrature's)
  const std::vector<Eigen::Vector3d> c{
      {1.2, 0.9, 1.5}, {0.4, -0.3, -2.2}, {2.5, 0.5, 3.0}, {2.5, 0.5, 3.3}, {0.0, 0.0, 1.55}};
  const std::vector<double> tol{1e-10, 1e-10, 1e-10, 1e-10, 1e-6};
  const double r = 0.4;
  const auto v = solver::probe(vs, {x}, {zero}, std::vector<solver::Body>{solver::Body::rigid_particle()}, c, r);
  REQUIRE(v.size() == c.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    const auto& pv = v[k];
    const Eigen::Vector3d u = sphere_in_shear(pv.center, 1.0), lap = laplacian(pv.center, 1.0, 1e-3);
    INFO("centre " << pv.center.transpose() << ": u " << pv.u.transpose() << " exact " << u.transpose() << "; lap "
                   << pv.laplacian.transpose() << " exact " << lap.transpose());
    // away from the sphere u to round-off; the reference Laplacian itself is a difference quotient,
    // good to about 2e-7 here; the Laplacian from the two means has the error of u times 8/r^2
    CHECK((pv.u - u).norm() < tol[k]);
    CHECK((pv.laplacian - lap).norm() < 1e-6 + 100 * tol[k]);
    CHECK((pv.mean - (u + r * r / 6.0 * lap)).norm() < 1e-7 + 10 * tol[k]);
  }
}

TEST_CASE("Probes: a radius that is not positive is refused", "[solver]") {
  FreeSpace fs(4);
  CHECK_THROWS_WITH(solver::probe(fs.solver, {}, {}, {}, {Eigen::Vector3d::Zero()}, 0.0),
                    Catch::Contains("radius must be positive"));
}

namespace {
// the free-space Stokeslet G = I/r + x x^T/r^3 and its Laplacian 2 I/r^3 - 6 x x^T/r^5
Eigen::Matrix3d stokeslet(const Eigen::Vector3d& x) {
  const double r = x.norm();
  return Eigen::Matrix3d::Identity() / r + x * x.transpose() / std::pow(r, 3);
}
Eigen::Matrix3d stokeslet_laplacian(const Eigen::Vector3d& x) {
  const double r = x.norm();
  return 2.0 * Eigen::Matrix3d::Identity() / std::pow(r, 3) - 6.0 * x * x.transpose() / std::pow(r, 5);
}
}  // namespace

TEST_CASE("Cell velocities: two spheres with uniform loads, exactly, and split into each sphere's part", "[solver]") {
  // A sphere of radius a (lambda = 1) carrying a uniform load f moves like a rigid sphere under the
  // force F = 4 pi a^2 f: U = F/(6 pi a) = 2a/3 f; outside it its flow is (1/8 pi)(G + a^2/6 lap G) F
  // (the mean-value theorem), and an unloaded sphere of radius b moves with that flow's volume mean,
  // (1/8 pi)(G + (a^2/6 + b^2/10) lap G) F at its centre. With the shear x e_z on top.
  const int p = 12;
  FreeSpace fs(p);
  solver::VelocitySolver& vs = fs.solver;
  const double a = 1.0, b = 0.7;
  const Eigen::Vector3d c1(0.0, 0.0, 0.0), c2(0.5, 1.0, 2.6), f1(0.3, -0.2, 0.5), f2(-0.1, 0.4, 0.2);
  const std::vector<sh::ShVector> x{surface::shapes::sphere(p, a, c1), surface::shapes::sphere(p, b, c2)};
  auto uniform = [&](const Eigen::Vector3d& v) {
    return surface::shapes::from_function(p, [v](double, double) { return v; });
  };
  const sh::ShVector zero{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
  const std::vector<solver::Body> fluid{solver::Body::fluid(1.0), solver::Body::fluid(1.0)};
  auto shear = [](const Eigen::Vector3d& c) { return Eigen::Vector3d(0.0, 0.0, c[0]); };
  // the flow of sphere i (radius ri, load fi) averaged over the volume of the sphere of radius rj at cj
  auto induced = [](const Eigen::Vector3d& ci, double ri, const Eigen::Vector3d& fi, const Eigen::Vector3d& cj,
                    double rj) {
    const Eigen::Vector3d F = 4.0 * std::numbers::pi * ri * ri * fi, r = cj - ci;
    return Eigen::Vector3d((stokeslet(r) + (ri * ri / 6.0 + rj * rj / 10.0) * stokeslet_laplacian(r)) * F /
                           (8.0 * std::numbers::pi));
  };
  auto velocities = [&](const std::vector<sh::ShVector>& f, const std::vector<solver::Body>& bodies,
                        const std::vector<sh::ShVector>& xs) {
    std::vector<Eigen::Vector3d> v;
    for (const auto& m : solver::cell_velocities(vs, xs, f, bodies)) v.push_back(m.velocity);
    return v;
  };
  const auto v_all = velocities({uniform(f1), uniform(f2)}, fluid, x);
  const auto v_1 = velocities({uniform(f1), zero}, fluid, x);
  const auto v_2 = velocities({zero, uniform(f2)}, fluid, x);
  const auto v_0 = velocities({zero, zero}, fluid, x);
  const auto m = solver::cell_velocities(vs, x, {zero, zero}, fluid);
  CHECK((m[0].centroid - c1).norm() < 1e-12);
  CHECK((m[1].centroid - c2).norm() < 1e-12);
  REQUIRE(v_all.size() == 2);
  const Eigen::Vector3d e1 = shear(c1) + 2.0 * a / 3.0 * f1 + induced(c2, b, f2, c1, a);
  const Eigen::Vector3d e2 = shear(c2) + 2.0 * b / 3.0 * f2 + induced(c1, a, f1, c2, b);
  INFO("sphere 1 " << v_all[0].transpose() << " exact " << e1.transpose() << "; sphere 2 " << v_all[1].transpose()
                   << " exact " << e2.transpose());
  CHECK((v_all[0] - e1).norm() < 1e-8);
  CHECK((v_all[1] - e2).norm() < 1e-8);
  // each part on its own: the unloaded spheres follow the shear and the other's flow
  CHECK((v_0[0] - shear(c1)).norm() < 1e-12);
  CHECK((v_0[1] - shear(c2)).norm() < 1e-12);
  CHECK((v_1[1] - shear(c2) - induced(c1, a, f1, c2, b)).norm() < 1e-8);
  CHECK((v_2[0] - shear(c1) - induced(c2, b, f2, c1, a)).norm() < 1e-8);
  CHECK((v_1[0] - shear(c1) - 2.0 * a / 3.0 * f1).norm() < 1e-8);
  // a free rigid sphere in the same shear translates with it
  const auto v_r = velocities({zero}, std::vector<solver::Body>{solver::Body::rigid_particle()}, {x[1]});
  CHECK((v_r[0] - shear(c2)).norm() < 1e-8);
}
