// The semi-implicit scheme on a bending-dominated capsule, at a step ten times beyond the explicit
// stability limit (physics.md section 7: explicit bending is limited by dt ~ 1/(kb p^3)).
#include <catch2/catch.hpp>
#include <cmath>

#include "bics/solver/simulation.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;

namespace {
struct Bending {
  kernels::FreeSpaceKernel kernel;
  solver::VelocitySolver vs, lin;
  solver::CellModel model;
  static solver::Discretization disc() {
    solver::Discretization d;
    d.p = 8;
    d.q_smooth = d.q_singular = 16;
    return d;
  }
  static std::vector<solver::CellSpec> cells() {
    std::vector<solver::CellSpec> c(1);
    c[0].membrane = std::make_unique<membrane::Membrane>(surface::shapes::sphere(8), 16);
    c[0].membrane->add(std::make_unique<membrane::SkalakLaw>(1.0, 1.0));
    c[0].membrane->add(std::make_unique<membrane::HelfrichLaw>(20.0));  // bending-dominated
    return c;
  }
  Bending() : vs(kernel, {1.0}, disc(), PETSC_COMM_SELF), lin(kernel, {0.0}, disc(), PETSC_COMM_SELF), model(vs, cells()) {}
  sh::ShVector run(solver::SimulationOptions::Stepper st, double dt, double T, int* its = nullptr) {
    solver::SimulationOptions o;
    o.stepper = st;
    o.dt = dt;
    solver::Simulation sim(model, {surface::shapes::smoothly_deformed(surface::shapes::sphere(8), 0.1)}, o, &lin);
    while (sim.time() < T - 1e-12) sim.step();
    if (its) *its = 0;
    return sim.shapes()[0];
  }
};
double distance(const sh::ShVector& a, const sh::ShVector& b) {
  const sh::ShTransform t(8);
  const sh::GridVector ga = t.synthesize(a), gb = t.synthesize(b);
  return ((ga[0] - gb[0]).square() + (ga[1] - gb[1]).square() + (ga[2] - gb[2]).square()).sqrt().maxCoeff();
}
}  // namespace

TEST_CASE("Semi-implicit steps ten times beyond the explicit bending limit stay stable and accurate", "[solver][hard]") {
  Bending b;
  using St = solver::SimulationOptions::Stepper;
  // explicit Heun: stable at dt = 5e-4, unstable at 1e-3 (measured), so the limit lies below 1e-3
  const sh::ShVector ref = b.run(St::Heun2, 5e-4, 0.2);
  CHECK_THROWS(b.run(St::Heun2, 1e-3, 0.2));  // stops with a message instead of writing NaN
  const sh::ShVector semi = b.run(St::SemiImplicit, 1e-2, 0.2);
  const sh::ShVector semi_half = b.run(St::SemiImplicit, 5e-3, 0.2);
  const double e1 = distance(semi, ref), e2 = distance(semi_half, ref);
  INFO("semi-implicit shape error: dt = 0.01 " << e1 << ", dt = 0.005 " << e2);
  // measured 2.6e-3 and 9.4e-4 (shape distance against explicit Heun at dt = 5e-4): first order
  CHECK(e1 < 5e-3);
  CHECK(e2 < 0.7 * e1);
  const sh::ShTransform t(8);
  const double V0 = surface::Surface(t, surface::shapes::smoothly_deformed(surface::shapes::sphere(8), 0.1)).volume();
  CHECK(std::abs(surface::Surface(t, semi).volume() / V0 - 1) < 1e-3);
}
