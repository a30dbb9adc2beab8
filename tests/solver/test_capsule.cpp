// Initially spherical capsules in unbounded shear against Barthes-Biesel & Rallison (1981),
// small deformation (docs/theory.md section 10): neo-Hookean D = (25/12) Ca, Skalak D = (5/4)(2 + 3C)/(1 + 2C) Ca,
// Ca = mu gamma_dot a/G_s.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <numbers>

#include "bics/diagnostics/shape.hpp"
#include "bics/solver/model.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;

namespace {
double steady_D(std::unique_ptr<membrane::MembraneLaw> law, int p, double dt, double T, double* volume_error) {
  kernels::FreeSpaceKernel kernel;
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  solver::VelocitySolver vs(kernel, {1.0}, d, PETSC_COMM_SELF);
  std::vector<solver::CellSpec> cells(1);
  const sh::ShVector x0 = surface::shapes::sphere(p);
  cells[0].membrane = std::make_unique<membrane::Membrane>(x0, 2 * p);
  cells[0].membrane->add(std::move(law));
  solver::CellModel model(vs, std::move(cells));
  std::vector<sh::ShVector> x{x0};
  const int n = int(std::lround(T / dt));
  for (int s = 0; s < n; ++s)
    solver::rk_step(
        solver::RkScheme::Heun2, [&](double, const std::vector<sh::ShVector>& y) { return model.velocity(y); }, s * dt,
        dt, x);
  sh::ShTransform tp(p);
  const surface::Surface s(tp, x[0]);
  *volume_error = std::abs(s.volume() / (4 * std::numbers::pi / 3) - 1);
  return diagnostics::taylor_deformation(s).D;
}
}  // namespace

TEST_CASE("Capsule in shear: neo-Hookean and Skalak at small Ca within 3% of Barthes-Biesel & Rallison",
          "[solver][validation]") {
  struct Case {
    std::string name;
    double Ca;
    std::function<std::unique_ptr<membrane::MembraneLaw>(double Gs)> law;
    double theory;  // D/Ca
    double dt, T;   // T: several membrane relaxation times (steady to 1e-4 in D)
  };
  const std::vector<Case> cases = {
      {"neo-Hookean", 0.02, [](double Gs) { return std::make_unique<membrane::NeoHookeanLaw>(Gs); }, 25.0 / 12.0, 0.002,
       0.8},
      {"Skalak C = 1", 0.02, [](double Gs) { return std::make_unique<membrane::SkalakLaw>(Gs, 1.0); }, 25.0 / 12.0,
       0.001, 0.8},
      {"Skalak C = 10", 0.01, [](double Gs) { return std::make_unique<membrane::SkalakLaw>(Gs, 10.0); },
       1.25 * 32.0 / 21.0, 0.00025, 0.4}};
  // measured D/Ca at p = 8: 2.0860, 2.0712, 1.8928 (0.13%, 0.58%, 0.63% from the theory)
  for (const Case& c : cases) {
    double verr = 0;
    const double D = steady_D(c.law(1.0 / c.Ca), 8, c.dt, c.T, &verr);
    INFO(c.name << ", Ca = " << c.Ca << ": D/Ca = " << D / c.Ca << " (theory " << c.theory << ")");
    CHECK(std::abs(D / c.Ca - c.theory) < 0.03 * c.theory);
    CHECK(verr < 1e-6);
  }
}
