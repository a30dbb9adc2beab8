// Hard cases of the boundary-integral solver ([hard]): long runs of strongly deformed or
// high-viscosity-contrast cells, each with no NaN, a volume error below 1e-3 and, where a linear
// solve is needed, a bound on the GMRES iterations. Measured values are in docs/validation.md.
#include <catch2/catch.hpp>
#include <cmath>

#include "bics/diagnostics/shape.hpp"
#include "bics/scene/build.hpp"
#include "bics/surface/surface.hpp"

using namespace bics;

namespace {
struct Run {
  double volume_error = 0, area_error = 0, D_max = 0;
  int iterations_max = 0;
  bool finite = true;
  double t = 0;
};
Run run(const std::string& text, double t_end) {
  const scene::Scene s = scene::parse_scene(text, "hard.toml");
  scene::RunModel m = scene::build(s, PETSC_COMM_SELF);
  solver::Simulation sim(*m.model, m.initial, scene::simulation_options(s));
  const sh::ShTransform tp(s.numerics.p);
  Run r;
  while (sim.time() < t_end - 1e-9 && r.finite) {
    sim.step(t_end);
    const surface::Surface surf(tp, sim.shapes()[0]);
    r.finite = std::isfinite(surf.volume()) && std::isfinite(surf.area());
    r.volume_error = std::max(r.volume_error, std::abs(sim.drift()[0].volume_error));
    r.area_error = std::max(r.area_error, std::abs(sim.drift()[0].area_error));
    r.D_max = std::max(r.D_max, diagnostics::taylor_deformation(surf).D);
    r.iterations_max = std::max(r.iterations_max, m.model->last_iterations());
  }
  r.t = sim.time();
  return r;
}
}  // namespace

TEST_CASE("A drop with viscosity ratio 10 in shear: bounded GMRES iterations for 4 strain units", "[solver][hard]") {
  const Run r = run("[[cell]]\nmodel = \"drop\"\nCa = 0.1\nviscosity_ratio = 10.0\n"
                    "[numerics]\np = 8\nupsample = 2\nintegrator = \"rk4\"\ndt = 0.05\n",
                    4.0);
  INFO("t = " << r.t << ", volume error " << r.volume_error << ", D max " << r.D_max << ", GMRES iterations max "
              << r.iterations_max);
  CHECK(r.finite);
  CHECK(r.t > 4.0 - 1e-9);
  CHECK(r.volume_error < 1e-3);
  CHECK(r.iterations_max > 0);
  CHECK(r.iterations_max <= 20);  // second kind: measured 12
  CHECK(r.D_max < 0.2);           // a high-viscosity drop deforms little (Taylor: D -> 5 Ca/(4 lambda) as lambda grows)
}

TEST_CASE("An RBC (reduced volume 0.64) at Ca = 0.05 for 20 strain units", "[solver][hard]") {
  const Run r = run("[[cell]]\nmodel = \"rbc\"\nlaw = \"neo-hookean\"\nCa = 0.05\nbending = 0.0024\naxis = [0.0, 1.0, 0.0]\n"
                    "[numerics]\np = 8\nupsample = 2\nintegrator = \"adaptive\"\ntolerance = 1e-4\ndt = 0.01\n",
                    20.0);
  INFO("t = " << r.t << ", volume error " << r.volume_error << ", area error " << r.area_error << ", D max " << r.D_max);
  CHECK(r.finite);
  CHECK(r.t > 20.0 - 1e-9);
  CHECK(r.volume_error < 1e-3);  // measured 6.8e-4
  CHECK(r.area_error < 1e-2);
  CHECK(r.D_max < 0.6);
}

TEST_CASE("An RBC (reduced volume 0.64) at Ca = 1 for 20 strain units", "[solver][hard]") {
  // strongly deformed (D ~ 0.6): Skalak C = 10 keeps the area; upsample 3 keeps the volume drift,
  // a quadrature error growing linearly in time, below 1e-3 (2.5e-3 with C = 1 at upsample 2)
  const Run r = run("[[cell]]\nmodel = \"rbc\"\nlaw = \"skalak\"\nC = 10.0\nCa = 1.0\nbending = 0.0024\naxis = [0.0, 1.0, 0.0]\n"
                    "[numerics]\np = 8\nupsample = 3\nintegrator = \"adaptive\"\ntolerance = 1e-5\ndt = 0.01\n",
                    20.0);
  INFO("t = " << r.t << ", volume error " << r.volume_error << ", area error " << r.area_error << ", D max " << r.D_max);
  CHECK(r.finite);
  CHECK(r.t > 20.0 - 1e-9);
  CHECK(r.volume_error < 1e-3);  // measured 8.8e-4
  CHECK(r.area_error < 2e-2);
  CHECK(r.D_max < 0.9);
}
