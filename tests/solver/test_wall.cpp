// A wall-bounded run differs from a free-space run only by the kernel object: a drop in shear next
// to one wall (Blake's kernel) migrates away from it, while in free space it does not move across
// the streamlines.
#include <catch2/catch.hpp>
#include <cmath>

#include "bics/kernels/blake.hpp"
#include "bics/solver/simulation.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;

namespace {
double drift_across(const kernels::Kernel& kernel, double* volume_error) {
  const int p = 8;
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  solver::VelocitySolver vs(kernel, {1.0}, d, PETSC_COMM_SELF);  // u_inf = x e_z vanishes on the wall x = 0
  const Eigen::Vector3d c(1.6, 0.0, 0.0);                        // gap 0.6 to the wall
  const sh::ShVector x0 = surface::shapes::sphere(p, 1.0, c);
  std::vector<solver::CellSpec> cells(1);
  cells[0].membrane = std::make_unique<membrane::Membrane>(x0, 2 * p);
  cells[0].membrane->add(std::make_unique<membrane::SurfaceTensionLaw>(1.0 / 0.1));  // Ca = 0.1
  solver::CellModel model(vs, std::move(cells));
  solver::SimulationOptions o;
  o.stepper = solver::SimulationOptions::Stepper::Classic4;
  o.dt = 0.01;
  solver::Simulation sim(model, {x0}, o);
  while (sim.time() < 1.0 - 1e-12) sim.step();
  *volume_error = std::abs(sim.drift()[0].volume_error);
  sh::ShTransform tp(p);
  return surface::Surface(tp, sim.shapes()[0]).centroid().x() - c.x();
}
}  // namespace

TEST_CASE("Drop next to a wall migrates away from it; in free space it does not", "[solver][walls]") {
  double vw = 0, vf = 0;
  const double wall = drift_across(kernels::BlakeKernel(0.0, 1), &vw);
  const double free = drift_across(kernels::FreeSpaceKernel(), &vf);
  INFO("lateral displacement after one strain unit: one wall " << wall << ", free space " << free);
  CHECK(wall > 1e-3);
  CHECK(std::abs(free) < 1e-9);
  CHECK(vw < 1e-5);
  CHECK(vf < 1e-5);
}

TEST_CASE("The one-wall kernel refuses the double layer with a message", "[solver][walls]") {
  const int p = 6;
  kernels::BlakeKernel kernel(0.0, 1);
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  solver::VelocitySolver vs(kernel, {1.0}, d, PETSC_COMM_SELF);
  const sh::ShVector x = surface::shapes::sphere(p, 1.0, Eigen::Vector3d(2, 0, 0));
  const sh::ShVector zero{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
  CHECK_THROWS_WITH(vs.solve({x}, {zero}, std::vector<double>{3.0}), Catch::Contains("not implemented yet"));
}
