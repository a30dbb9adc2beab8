// The semi-implicit schemes: on a bending-dominated capsule at a step ten times beyond the explicit
// stability limit (docs/theory.md section 6: explicit bending is limited by dt ~ 1/(kb p^3)), Euler at
// first and ROS2 at second order; and the per-cell preconditioner on a red cell whose Skalak
// membrane (C = 200) makes the step stiff.
#include <catch2/catch.hpp>
#include <cmath>

#include "bics/solver/simulation.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;

namespace {
// One cell in unbounded shear (free-space kernel, grids of order 2p) with its stiff membrane.
struct Stiff {
  kernels::FreeSpaceKernel kernel;
  solver::VelocitySolver vs, lin;
  solver::CellModel model;
  sh::ShVector x0;
  static solver::Discretization disc(int p) {
    solver::Discretization d;
    d.p = p;
    d.q_smooth = d.q_singular = 2 * p;
    return d;
  }
  Stiff(int p, std::vector<solver::CellSpec> cells, sh::ShVector start)
      : vs(kernel, {1.0}, disc(p), PETSC_COMM_SELF),
        lin(kernel, {0.0}, disc(p), PETSC_COMM_SELF),
        model(vs, std::move(cells)),
        x0(std::move(start)) {}
  // the shape after steps of dt up to T; the GMRES iterations of the semi-implicit steps
  sh::ShVector run(solver::SimulationOptions o, double T, int* iterations = nullptr) {
    solver::Simulation sim(model, {x0}, o, &lin);
    if (iterations) *iterations = 0;
    while (sim.time() < T - 1e-12) {
      sim.step();
      if (iterations) *iterations += sim.semi_implicit()->last_iterations();
    }
    return sim.shapes()[0];
  }
};

// p = 8, a weak Skalak membrane with Helfrich kappa_b = 20, started from a deformed sphere
struct Bending : Stiff {
  static std::vector<solver::CellSpec> cells() {
    std::vector<solver::CellSpec> c(1);
    c[0].membrane = std::make_unique<membrane::Membrane>(surface::shapes::sphere(8), 16);
    c[0].membrane->add(std::make_unique<membrane::SkalakLaw>(1.0, 1.0));
    c[0].membrane->add(std::make_unique<membrane::HelfrichLaw>(20.0));  // bending-dominated
    return c;
  }
  Bending() : Stiff(8, cells(), surface::shapes::smoothly_deformed(surface::shapes::sphere(8), 0.1)) {}
  sh::ShVector run(solver::SimulationOptions::Stepper st, double dt, double T, int order = 1) {
    solver::SimulationOptions o;
    o.stepper = st;
    o.dt = dt;
    o.semi.order = order;
    return Stiff::run(o, T);
  }
};

double distance(const sh::ShVector& a, const sh::ShVector& b) {
  const sh::ShTransform t(a[0].p);
  const sh::GridVector ga = t.synthesize(a), gb = t.synthesize(b);
  return ((ga[0] - gb[0]).square() + (ga[1] - gb[1]).square() + (ga[2] - gb[2]).square()).sqrt().maxCoeff();
}
}  // namespace

TEST_CASE("Semi-implicit steps ten times beyond the explicit bending limit stay stable and accurate",
          "[solver][hard]") {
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

TEST_CASE("ROS2 steps converge at second order beyond the explicit bending limit", "[solver][hard]") {
  Bending b;
  using St = solver::SimulationOptions::Stepper;
  const sh::ShVector ref = b.run(St::Heun2, 5e-4, 0.2);
  const double e1 = distance(b.run(St::SemiImplicit, 1e-2, 0.2, 2), ref);
  const double e2 = distance(b.run(St::SemiImplicit, 5e-3, 0.2, 2), ref);
  INFO("ROS2 shape error: dt = 0.01 " << e1 << ", dt = 0.005 " << e2 << " (ratio " << e1 / e2 << ")");
  CHECK(e1 < 5e-3);
  CHECK(e2 < 0.35 * e1);  // second order: 0.25
}

namespace {
// A red cell with the paper's nearly area-preserving Skalak membrane (C = 200) at Ca = 0.15 and the
// red cell's bending modulus: area dilation makes the step stiff (explicit steps of about 4e-4 at
// p = 8). p = 6.
std::vector<solver::CellSpec> stiff_rbc() {
  std::vector<solver::CellSpec> c(1);
  c[0].membrane = std::make_unique<membrane::Membrane>(surface::shapes::rbc_reference(6), 12);
  c[0].membrane->add(std::make_unique<membrane::SkalakLaw>(1.0 / 0.15, 200.0));
  c[0].membrane->add(std::make_unique<membrane::HelfrichLaw>(0.0024 / 0.15));
  return c;
}
}  // namespace

TEST_CASE("The per-cell preconditioner cuts the semi-implicit GMRES iterations of a stiff membrane, not the result",
          "[solver][hard]") {
  Stiff r(6, stiff_rbc(), surface::shapes::rbc_reference(6));
  solver::SimulationOptions o;
  o.stepper = solver::SimulationOptions::Stepper::SemiImplicit;
  o.dt = 0.01;  // four steps
  int plain = 0, preconditioned = 0;
  const sh::ShVector a = r.run(o, 0.04, &plain);
  o.semi.precondition_every = 20;
  const sh::ShVector b = r.run(o, 0.04, &preconditioned);
  const double d = distance(a, b);
  INFO("GMRES iterations over 4 steps: " << plain << " without, " << preconditioned
                                         << " with the preconditioner; "
                                            "shapes differ by "
                                         << d);
  CHECK(preconditioned * 4 <= plain);
  CHECK(d < 1e-6);  // both solved to the GMRES tolerance 1e-8 of steps of size 1e-2
}
