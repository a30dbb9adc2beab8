// The run loop: conservation logged every step, the volume correction applied and logged only when
// asked for, filters, and the adaptive stepper against fixed steps.
#include <catch2/catch.hpp>
#include <cmath>

#include "bics/diagnostics/shape.hpp"
#include "bics/io/checkpoint.hpp"
#include "bics/solver/simulation.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;

namespace {
struct DropSetup {
  kernels::FreeSpaceKernel kernel;
  solver::VelocitySolver vs;
  solver::CellModel model;
  static solver::Discretization disc(int p) {
    solver::Discretization d;
    d.p = p;
    d.q_smooth = d.q_singular = 2 * p;
    return d;
  }
  static std::vector<solver::CellSpec> drop(int p, double Ca) {
    std::vector<solver::CellSpec> cells(1);
    cells[0].membrane = std::make_unique<membrane::Membrane>(surface::shapes::sphere(p), 2 * p);
    cells[0].membrane->add(std::make_unique<membrane::SurfaceTensionLaw>(1.0 / Ca));
    return cells;
  }
  DropSetup(int p, double Ca) : vs(kernel, {1.0}, disc(p), PETSC_COMM_SELF), model(vs, drop(p, Ca)) {}
};

solver::SimulationOptions classic4(double dt) {
  solver::SimulationOptions o;
  o.stepper = solver::SimulationOptions::Stepper::Classic4;
  o.dt = dt;
  return o;
}
}  // namespace

TEST_CASE("Simulation logs volume and area drift every step, corrects only when asked, and logs it", "[solver]") {
  const int p = 8;
  DropSetup setup(p, 0.05);
  const solver::SimulationOptions o = classic4(0.005);
  solver::Simulation sim(setup.model, {surface::shapes::sphere(p)}, o);
  for (int s = 0; s < 10; ++s) sim.step();
  CHECK(sim.steps() == 10);
  CHECK(sim.time() == Approx(0.05));
  CHECK(std::abs(sim.drift()[0].volume_error) < 1e-6);
  CHECK(sim.drift()[0].area_error > 1e-4);  // the drop deforms: area grows
  CHECK(sim.log().empty());

  // a threshold below the natural drift triggers the correction, which reduces the error
  solver::SimulationOptions oc = o;
  oc.volume_correction_above = 1e-13;
  solver::Simulation simc(setup.model, {surface::shapes::sphere(p)}, oc);
  for (int s = 0; s < 10; ++s) simc.step();
  REQUIRE_FALSE(simc.log().empty());
  CHECK_THAT(simc.log()[0], Catch::Contains("volume corrected"));
  CHECK(std::abs(simc.drift()[0].volume_error) < std::abs(sim.drift()[0].volume_error));
}

TEST_CASE("A snapshot restored into a fresh Simulation continues the same run exactly", "[solver][io]") {
  const int p = 8;
  DropSetup setup(p, 0.05);
  const solver::SimulationOptions o = classic4(0.005);
  solver::Simulation sim(setup.model, {surface::shapes::sphere(p)}, o);
  for (int s = 0; s < 6; ++s) sim.step();
  const io::Checkpoint c = io::snapshot(sim, p, MPI_COMM_SELF, 1.5);
  CHECK(c.wall_seconds == 1.5);
  REQUIRE(c.shapes.size() == 1);
  solver::Simulation again(setup.model, {surface::shapes::sphere(p)}, o);
  io::restore(again, c, 0, 1, o.dt);
  CHECK(again.steps() == 6);
  CHECK(again.time() == sim.time());
  CHECK(again.initial_volumes() == sim.initial_volumes());
  for (int s = 0; s < 4; ++s) {
    sim.step();
    again.step();
  }
  for (int k = 0; k < 3; ++k) CHECK((again.shapes()[0][k].c - sim.shapes()[0][k].c).cwiseAbs().maxCoeff() == 0.0);
  // resampled from a checkpoint of another order: padded with zeros, the same surface
  io::Checkpoint low = c;
  low.shapes = {sh::resample(c.shapes[0], 6)};
  solver::Simulation padded(setup.model, {surface::shapes::sphere(p)}, o);
  io::restore(padded, low, 0, 1, o.dt, p);
  REQUIRE(padded.shapes()[0][0].p == p);
  CHECK((padded.shapes()[0][0].c - sh::resample(low.shapes[0], p)[0].c).cwiseAbs().maxCoeff() == 0.0);
  // cells the checkpoint does not hold are refused with the count
  CHECK_THROWS_WITH(io::restore(again, c, 1, 1, o.dt), Catch::Contains("checkpoint holds 1 cells"));
}

TEST_CASE("Simulation: a filter acts on every step, and the adaptive stepper agrees with fixed steps", "[solver]") {
  const int p = 8;
  DropSetup setup(p, 0.05);
  solver::SimulationOptions o;
  o.stepper = solver::SimulationOptions::Stepper::Heun2;
  o.dt = 0.004;
  o.filter = [](int l, int) { return l <= 6 ? 1.0 : 0.0; };
  solver::Simulation filtered(setup.model, {surface::shapes::sphere(p)}, o);
  for (int s = 0; s < 5; ++s) filtered.step();
  CHECK(filtered.shapes()[0][2].degree_norm(7) == 0.0);
  CHECK(filtered.shapes()[0][2].degree_norm(2) > 0.0);

  solver::SimulationOptions fixed;
  fixed.stepper = solver::SimulationOptions::Stepper::Classic4;
  fixed.dt = 0.002;
  solver::SimulationOptions adapt;
  adapt.stepper = solver::SimulationOptions::Stepper::Adaptive23;
  adapt.dt = 0.001;
  adapt.adaptive.rtol = 1e-6;
  adapt.adaptive.atol = 1e-8;
  solver::Simulation a(setup.model, {surface::shapes::sphere(p)}, fixed),
      b(setup.model, {surface::shapes::sphere(p)}, adapt);
  while (a.time() < 0.1 - 1e-12) a.step();
  while (b.time() < 0.1 - 1e-12) b.step(0.1);
  sh::ShTransform tp(p);
  const double Da = diagnostics::taylor_deformation(surface::Surface(tp, a.shapes()[0])).D;
  const double Db = diagnostics::taylor_deformation(surface::Surface(tp, b.shapes()[0])).D;
  INFO("D fixed " << Da << " at t = " << a.time() << ", adaptive " << Db << " at t = " << b.time() << " in "
                  << b.steps() << " steps");
  CHECK(b.time() == Approx(0.1).epsilon(1e-12));  // landed on the requested time
  CHECK(std::abs(Da - Db) < 1e-5);
}

TEST_CASE("Simulation: fixed steps keep the time on the multiples of dt over many steps, also after a restart",
          "[solver]") {
  // 200 sums of 0.02 land 3e-15 off 4; long runs (20000 steps) drift past the output
  // schedule's tolerance that way, so the time of a fixed step is a product
  const int p = 4;
  DropSetup setup(p, 1.0);
  solver::SimulationOptions o;
  o.stepper = solver::SimulationOptions::Stepper::Heun2;
  o.dt = 0.02;
  solver::Simulation sim(setup.model, {surface::shapes::sphere(p)}, o);
  double sum = 0;
  for (int s = 0; s < 200; ++s) {
    sim.step();
    sum += o.dt;
  }
  CHECK(sum != 4.0);  // what summing would give
  CHECK(sim.time() == 4.0);
  solver::Simulation again(setup.model, {surface::shapes::sphere(p)}, o);
  again.restore(1.0, 50, 0.02, sim.shapes(), sim.initial_volumes(), sim.initial_areas());
  for (int s = 0; s < 100; ++s) again.step();
  CHECK(again.steps() == 150);
  CHECK(again.time() == 1.0 + 100 * 0.02);
}
