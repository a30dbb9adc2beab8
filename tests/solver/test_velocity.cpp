// The velocity solver: GMRES only where a viscosity contrast asks for it, iteration counts bounded
// in p (second-kind equation), and the same numbers on any number of ranks.
#include <petscsys.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "bics/kernels/two_wall.hpp"
#include "bics/membrane/membrane.hpp"
#include "bics/solver/velocity.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;
namespace shapes = surface::shapes;

namespace {
sh::ShVector tension_load(const sh::ShVector& x, double sigma) {
  membrane::Membrane m(x, 2 * x[0].p);
  m.add(std::make_unique<membrane::SurfaceTensionLaw>(sigma));
  return m.load(x);
}
// The cells distributed (cell c on rank c % size) and solved on PETSC_COMM_WORLD: this rank's
// velocities and the global indices of its cells.
struct Distributed {
  std::vector<kernels::Points> u;
  std::vector<int> mine;
};
Distributed distributed_solve(const kernels::Kernel& kernel, const solver::Discretization& d,
                              const std::vector<sh::ShVector>& x, const std::vector<sh::ShVector>& f,
                              const std::vector<solver::Body>& bodies) {
  int rank = 0, size = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  std::vector<sh::ShVector> xl, fl;
  std::vector<solver::Body> ll;
  Distributed r;
  for (int c = 0; c < int(x.size()); ++c)
    if (c % size == rank) xl.push_back(x[c]), fl.push_back(f[c]), ll.push_back(bodies[c]), r.mine.push_back(c);
  solver::VelocitySolver par(kernel, {1.0}, d, PETSC_COMM_WORLD);
  r.u = par.solve(xl, fl, ll);
  return r;
}
}  // namespace

TEST_CASE("GMRES iterations stay bounded as p grows (lambda = 5 and 0.2)", "[solver]") {
  kernels::FreeSpaceKernel kernel;
  for (double lambda : {5.0, 0.2}) {
    std::vector<int> its;
    for (int p : {8, 12, 16}) {
      solver::Discretization d;
      d.p = p;
      d.q_smooth = d.q_singular = 2 * p;
      solver::VelocitySolver vs(kernel, {1.0}, d, PETSC_COMM_SELF);
      const sh::ShVector x = shapes::smoothly_deformed(shapes::capsule_reference(p, 0.98), 0.1);
      vs.solve({x}, {tension_load(x, 2.0)}, std::vector<double>{lambda});
      its.push_back(vs.last_iterations());
    }
    INFO("lambda = " << lambda << ": iterations " << its[0] << ", " << its[1] << ", " << its[2]);
    CHECK(its[0] > 0);
    CHECK(its[2] <= its[0] + 2);
    CHECK(its[2] <= 20);
  }
}

TEST_CASE("Velocities do not depend on the number of ranks", "[solver][parallel]") {
  int rank = 0, size = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  const int p = 8;
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  kernels::FreeSpaceKernel kernel;
  // two deformed drops three radii apart along the flow
  const std::vector<sh::ShVector> x = {
      shapes::transformed(shapes::smoothly_deformed(shapes::sphere(p), 0.05), Eigen::Matrix3d::Identity(),
                          Eigen::Vector3d(0.2, 0, -1.5)),
      shapes::transformed(shapes::smoothly_deformed(shapes::sphere(p), 0.08), Eigen::Matrix3d::Identity(),
                          Eigen::Vector3d(-0.2, 0.1, 1.5))};
  const std::vector<sh::ShVector> f = {tension_load(x[0], 3.0), tension_load(x[1], 2.0)};
  using solver::Body;
  for (const std::vector<Body>& bodies :
       {std::vector<Body>{Body::fluid(), Body::fluid()}, std::vector<Body>{Body::fluid(4.0), Body::fluid(0.5)},
        std::vector<Body>{Body::rigid_particle(), Body::fluid(0.5)}}) {
    const bool explicit_case = !bodies[0].rigid && bodies[0].lambda == 1.0 && bodies[1].lambda == 1.0;
    solver::VelocitySolver serial(kernel, {1.0}, d, PETSC_COMM_SELF);
    const std::vector<kernels::Points> ref = serial.solve(x, f, bodies);
    const auto [u, mine] = distributed_solve(kernel, d, x, f, bodies);
    for (std::size_t k = 0; k < mine.size(); ++k) {
      const double err = (u[k] - ref[mine[k]]).cwiseAbs().maxCoeff();
      INFO("body 0 " << (bodies[0].rigid ? "rigid" : "fluid") << ", lambda = (" << bodies[0].lambda << ", "
                     << bodies[1].lambda << "), cell " << mine[k] << ", rank " << rank << ": " << err);
      if (explicit_case)
        CHECK(err == 0.0);
      else
        CHECK(err < 1e-9);
    }
  }
}

TEST_CASE("Near-singular interactions: two spheres 0.05 apart, exact single-layer fields", "[solver]") {
  // uniform traction 1.5 U_j on unit sphere j gives U_j on its own surface and the Stokes flow past a
  // translating sphere outside it (docs/theory.md section 10); the total on sphere 1 is U_1 + that flow of sphere 2.
  const int p = 12;
  const double gap = 0.05;
  const Eigen::Vector3d c1(0, 0, 0), c2(0, 0, 2 + gap), U1(0.2, 0.1, -0.3), U2(-0.5, 0.4, 0.6);
  auto uniform = [&](const Eigen::Vector3d& U) {
    sh::ShVector f{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
    for (int c = 0; c < 3; ++c) f[c](0, 0) = 1.5 * U[c] * std::sqrt(4 * std::numbers::pi);
    return f;
  };
  auto stokes = [](const Eigen::Vector3d& U, const Eigen::Vector3d& r) {
    const double d = r.norm(), ur = U.dot(r);
    return Eigen::Vector3d(0.75 * (U / d + ur * r / std::pow(d, 3)) +
                           0.25 * (U / std::pow(d, 3) - 3 * ur * r / std::pow(d, 5)));
  };
  const std::vector<sh::ShVector> x = {shapes::sphere(p, 1.0, c1), shapes::sphere(p, 1.0, c2)};
  const std::vector<sh::ShVector> f = {uniform(U1), uniform(U2)};
  kernels::FreeSpaceKernel kernel;
  double err[2];
  int near_targets = 0;
  for (int near = 0; near < 2; ++near) {
    solver::Discretization d;
    d.p = p;
    d.q_smooth = d.q_singular = 2 * p;
    d.near_singular = near == 1;
    solver::VelocitySolver vs(kernel, {0.0}, d, PETSC_COMM_SELF);
    const std::vector<kernels::Points> u = vs.solve(x, f, std::vector<double>{1.0, 1.0});
    if (near) near_targets = vs.last_near_targets();
    sh::ShTransform tp(p);
    const surface::Surface s1(tp, x[0]);
    double e = 0;
    for (Eigen::Index j = 0; j < u[0].rows(); ++j) {
      const Eigen::Vector3d xj(s1.position()[0](j), s1.position()[1](j), s1.position()[2](j));
      e = std::max(e, (u[0].row(j).transpose() - U1 - stokes(U2, xj - c2)).norm());
    }
    err[near] = e;
  }
  INFO("largest error on sphere 1: smooth rule " << err[0] << ", near-singular " << err[1] << " (" << near_targets
                                                 << " near targets on both spheres)");
  CHECK(near_targets > 0);
  CHECK(err[1] < 1e-4);
  CHECK(err[1] < 0.05 * err[0]);
}

TEST_CASE("Velocities with the spectral smooth wall part do not depend on the number of ranks", "[solver][parallel]") {
  // two loaded capsules between walls W = 3 in the box 18 x 36 (the default scene's kind), the
  // single layer's smooth part by its Ewald-type split: every rank spreads every source, so the
  // numbers are the serial ones exactly
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  const int p = 6;
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  kernels::PeriodicTwoWallKernel kernel(3.0, kernels::TwoWallTable::Options{1e-6, "", PETSC_COMM_SELF}, 18.0, 36.0);
  kernel.enable_spectral_smooth(1e-6);
  const std::vector<sh::ShVector> x = {
      shapes::transformed(shapes::smoothly_deformed(shapes::capsule_reference(p, 0.98), 0.05),
                          Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.3, 0, -2.8)),
      shapes::transformed(shapes::smoothly_deformed(shapes::capsule_reference(p, 0.98), 0.08),
                          Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.3, 0.1, 2.8))};
  const std::vector<sh::ShVector> f = {tension_load(x[0], 3.0), tension_load(x[1], 2.0)};
  const std::vector<solver::Body> bodies = {solver::Body::fluid(), solver::Body::fluid()};
  solver::VelocitySolver serial(kernel, {1.0}, d, PETSC_COMM_SELF);
  const std::vector<kernels::Points> ref = serial.solve(x, f, bodies);
  const auto [u, mine] = distributed_solve(kernel, d, x, f, bodies);
  for (std::size_t k = 0; k < mine.size(); ++k) {
    INFO("cell " << mine[k] << ", rank " << rank);
    CHECK((u[k] - ref[mine[k]]).cwiseAbs().maxCoeff() == 0.0);
  }
}
