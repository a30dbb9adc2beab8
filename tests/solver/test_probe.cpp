// The flow at points (solver/probe.hpp) against the exact disturbance of a free rigid sphere in
// shear (Batchelor & Green 1972), u = u_inf - (R^5/r^5) E.x + (5/2) (x.E.x) x (R^5/r^7 - R^3/r^5),
// and its Laplacian; near the sphere (the probe spheres within the near-singular zone), away from it,
// and the sphere mean against Faxen's u + r^2/6 lap u.
#include <catch2/catch.hpp>
#include <cmath>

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
}  // namespace

TEST_CASE("Probes: the flow past a free rigid sphere in shear, its Laplacian and Faxen's mean", "[solver]") {
  const int p = 12;
  kernels::FreeSpaceKernel kernel;
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  solver::VelocitySolver vs(kernel, {1.0}, d, PETSC_COMM_SELF);
  const sh::ShVector x = surface::shapes::sphere(p, 1.0);
  const sh::ShVector zero{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
  // probes whose spheres stay 0.4 ... 3 from the sphere (two of them overlapping), and one 0.15 from
  // it (near-singular targets: their accuracy is the near-singular quadrature's)
  const std::vector<Eigen::Vector3d> c{{1.2, 0.9, 1.5}, {0.4, -0.3, -2.2}, {2.5, 0.5, 3.0}, {2.5, 0.5, 3.3}, {0.0, 0.0, 1.55}};
  const std::vector<double> tol{1e-10, 1e-10, 1e-10, 1e-10, 1e-6};
  const double r = 0.4;
  const auto v = solver::probe(vs, {x}, {zero}, std::vector<solver::Body>{solver::Body::rigid_particle()}, c, r);
  REQUIRE(v.size() == c.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    const auto& pv = v[k];
    const Eigen::Vector3d u = sphere_in_shear(pv.center, 1.0), lap = laplacian(pv.center, 1.0, 1e-3);
    INFO("centre " << pv.center.transpose() << ": u " << pv.u.transpose() << " exact " << u.transpose()
                   << "; lap " << pv.laplacian.transpose() << " exact " << lap.transpose());
    // away from the sphere u to round-off; the reference Laplacian itself is a difference quotient,
    // good to about 2e-7 here; the Laplacian from the two means has the error of u times 8/r^2
    CHECK((pv.u - u).norm() < tol[k]);
    CHECK((pv.laplacian - lap).norm() < 1e-6 + 100 * tol[k]);
    CHECK((pv.mean - (u + r * r / 6.0 * lap)).norm() < 1e-7 + 10 * tol[k]);
  }
}

TEST_CASE("Probes: a radius that is not positive is refused", "[solver]") {
  kernels::FreeSpaceKernel kernel;
  solver::Discretization d;
  d.p = 4;
  d.q_smooth = d.q_singular = 8;
  solver::VelocitySolver vs(kernel, {1.0}, d, PETSC_COMM_SELF);
  CHECK_THROWS_WITH(solver::probe(vs, {}, {}, {}, {Eigen::Vector3d::Zero()}, 0.0), Catch::Contains("radius must be positive"));
}
