// Hard cases of the boundary-integral solver ([hard]): long runs of strongly deformed or
// high-viscosity-contrast cells, each with no NaN, a volume error below 1e-3 and, where a linear
// solve is needed, a bound on the GMRES iterations. Measured values are in docs/validation.md.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "bics/diagnostics/shape.hpp"
#include "bics/scene/build.hpp"
#include "bics/surface/closest_point.hpp"
#include "bics/surface/surface.hpp"

using namespace bics;

namespace {
struct Run {
  double volume_error = 0, area_error = 0, D_max = 0, D_last = 0, D_min_late = 1e300, D_max_late = 0;
  int iterations_max = 0;
  bool finite = true;
  double t = 0;
};
// late: the time from which D_min_late, D_max_late are recorded
Run run(const std::string& text, double t_end, double late = 1e300) {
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
    r.D_last = diagnostics::taylor_deformation(surf).D;
    r.D_max = std::max(r.D_max, r.D_last);
    if (sim.time() >= late)
      r.D_min_late = std::min(r.D_min_late, r.D_last), r.D_max_late = std::max(r.D_max_late, r.D_last);
    r.iterations_max = std::max(r.iterations_max, m.model->last_iterations());
  }
  r.t = sim.time();
  return r;
}
}  // namespace

TEST_CASE("A drop with viscosity ratio 10 in shear: bounded GMRES iterations for 4 strain units", "[solver][hard]") {
  const Run r =
      run("[[cell]]\nmodel = \"drop\"\nCa = 0.1\nviscosity_ratio = 10.0\n"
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
  const Run r =
      run("[[cell]]\nmodel = \"rbc\"\nlaw = \"neo-hookean\"\nCa = 0.05\nbending = 0.0024\naxis = [0.0, 1.0, 0.0]\n"
          "[numerics]\np = 8\nupsample = 2\nintegrator = \"adaptive\"\ntolerance = 1e-4\ndt = 0.01\n",
          20.0);
  INFO("t = " << r.t << ", volume error " << r.volume_error << ", area error " << r.area_error << ", D max "
              << r.D_max);
  CHECK(r.finite);
  CHECK(r.t > 20.0 - 1e-9);
  CHECK(r.volume_error < 1e-3);  // measured 6.8e-4
  CHECK(r.area_error < 1e-2);
  CHECK(r.D_max < 0.6);
}

TEST_CASE("An RBC (reduced volume 0.64) at Ca = 1 for 20 strain units", "[solver][hard]") {
  // strongly deformed (D ~ 0.6): Skalak C = 10 keeps the area; upsample 3 keeps the volume drift,
  // a quadrature error growing linearly in time, below 1e-3 (2.5e-3 with C = 1 at upsample 2)
  const Run r =
      run("[[cell]]\nmodel = \"rbc\"\nlaw = \"skalak\"\nC = 10.0\nCa = 1.0\nbending = 0.0024\naxis = [0.0, 1.0, 0.0]\n"
          "[numerics]\np = 8\nupsample = 3\nintegrator = \"adaptive\"\ntolerance = 1e-5\ndt = 0.01\n",
          20.0);
  INFO("t = " << r.t << ", volume error " << r.volume_error << ", area error " << r.area_error << ", D max "
              << r.D_max);
  CHECK(r.finite);
  CHECK(r.t > 20.0 - 1e-9);
  CHECK(r.volume_error < 1e-3);  // measured 8.8e-4
  CHECK(r.area_error < 2e-2);
  CHECK(r.D_max < 0.9);
}

TEST_CASE("A drop in shear for 10 strain units: steady, its points moving with the normal velocity", "[solver][hard]") {
  // Without the normal-motion rule the tangential (tank-treading) velocity shears the
  // parametrization: D then wanders by 5 % and the volume error reaches 8e-4 within 5 strain units.
  const Run r = run("[[cell]]\nmodel = \"drop\"\nCa = 0.05\n[numerics]\np = 8\nupsample = 2\ndt = 0.01\n", 10.0, 2.0);
  INFO("D from " << r.D_min_late << " to " << r.D_max_late << " over t = 2 ... 10 (Taylor 0.0546875), volume error "
                 << r.volume_error);
  CHECK(r.finite);
  CHECK(r.volume_error < 1e-6);
  CHECK(r.D_max_late - r.D_min_late < 1e-4);
  CHECK(std::abs(r.D_last / 0.0546875 - 1.0) < 0.005);
}

TEST_CASE("A drop on the mid-plane between two walls: Shapira and Haber's confinement correction",
          "[solver][walls][validation]") {
  // D = Ca (19 lambda + 16)/(16 lambda + 16) [1 + 5.6996 (1 + 2.5 lambda)/(1 + lambda) (a/W)^3], lambda = 1
  const double Ca = 0.05, DT = Ca * 35.0 / 32.0;
  for (double W : {4.0, 6.0}) {
    const Run r = run("[domain]\nwalls = \"two\"\ngap = " + std::to_string(W) +
                          "\n[[cell]]\nmodel = \"drop\"\nCa = 0.05\n"
                          "[numerics]\np = 8\nupsample = 2\ndt = 0.01\n",
                      1.5);  // D is steady to 3e-4 by then
    const double Dsh = DT * (1.0 + 5.6996 * 3.5 / 2.0 / (W * W * W));
    INFO("W = " << W << ": D = " << r.D_last << ", Shapira-Haber " << Dsh << ", unbounded (Taylor) " << DT);
    CHECK(r.finite);
    CHECK(std::abs(r.D_last / Dsh - 1.0) < 0.01);  // measured -0.48 % (W = 4), -0.04 % (W = 6)
    // the wall's share of D, against the theory's (a/W)^3 term: higher orders in a/W remain
    CHECK((r.D_last - DT) / (Dsh - DT) == Approx(1.0).margin(0.06));  // measured 0.964, 0.991
  }
}

TEST_CASE("Two capsules crossing in shear at a minimum gap below 0.05 R", "[solver][hard]") {
  // spherical neo-Hookean capsules (Ca = 0.03) offset by 2 x 0.05 R across the streamlines: cell 1
  // (above) overtakes cell 2 and the two flatten against each other while passing, closest
  // (0.0488 R) just after their centres pass; the near-singular quadrature carries both cells
  // through. Softer capsules flatten more and stay further apart (Ca = 0.05, 2 x 0.04 R: 0.058 R;
  // 2 x 0.03 R: 0.055 R); data/scenes/crossing.toml (Ca = 0.02) comes to 0.045 R.
  const std::string text =
      "[[cell]]\nmodel = \"capsule\"\nreduced_volume = 1.0\nlaw = \"neo-hookean\"\nCa = 0.03\n"
      "center = [0.05, 0.0, -1.25]\n"
      "[[cell]]\nmodel = \"capsule\"\nreduced_volume = 1.0\nlaw = \"neo-hookean\"\nCa = 0.03\n"
      "center = [-0.05, 0.0, 1.25]\n"
      "[numerics]\np = 8\nupsample = 2\nintegrator = \"adaptive\"\ntolerance = 1e-4\ndt = 0.02\n";
  const scene::Scene s = scene::parse_scene(text, "crossing.toml");
  scene::RunModel m = scene::build(s, PETSC_COMM_SELF);
  solver::Simulation sim(*m.model, m.initial, scene::simulation_options(s));
  const sh::ShTransform tp(s.numerics.p);
  double gap_min = 1e300, t_gap_min = 0, volume_error = 0, energy_max = 0;
  bool finite = true;
  auto energy = [&]() {
    double e = 0;
    for (std::size_t i = 0; i < 2; ++i) e += m.model->cell(i).membrane->energy(sim.shapes()[i]);
    return e;
  };
  auto centroid = [&](std::size_t i) { return surface::Surface(tp, sim.shapes()[i]).centroid(); };
  const double t_end = 10.0;
  while (sim.time() < t_end - 1e-9 && finite) {
    sim.step(t_end);
    const double g = surface::min_signed_distance(sim.shapes()[0], sim.shapes()[1], 2 * s.numerics.p);
    if (g < gap_min) gap_min = g, t_gap_min = sim.time();
    for (std::size_t i = 0; i < 2; ++i) {
      finite = finite && std::isfinite(surface::Surface(tp, sim.shapes()[i]).volume());
      volume_error = std::max(volume_error, std::abs(sim.drift()[i].volume_error));
    }
    energy_max = std::max(energy_max, energy());
  }
  const Eigen::Vector3d d = centroid(1) - centroid(0);
  const double energy_end = energy(),
               gap_end = surface::min_signed_distance(sim.shapes()[0], sim.shapes()[1], 2 * s.numerics.p);
  INFO("minimum gap " << gap_min << " at t = " << t_gap_min << ", volume error " << volume_error << ", energy max "
                      << energy_max << ", at the end " << energy_end << ", dZ " << d.z() << ", dX " << d.x() << ", gap "
                      << gap_end);
  CHECK(finite);
  CHECK(sim.time() > t_end - 1e-9);
  CHECK(gap_min < 0.05);  // the near-contact case is reached (measured 0.0488)
  CHECK(gap_min > 0.0);   // and the surfaces never touch
  CHECK(volume_error < 1e-3);
  CHECK(d.z() < -2.0);  // cell 2 has passed cell 1 and moves away upstream
  CHECK(gap_end > 0.5);
  CHECK(-d.x() > 2 * 0.05);              // the crossing leaves the cells further apart across the streamlines
  CHECK(energy_max < 4.0 * energy_end);  // the compression while passing stays of the order of the steady deformation
}

TEST_CASE(
    "A stiff Skalak red cell (C = 200) keeps its place at the default upsample 3, at 2 its aliased loads propel it",
    "[solver][hard]") {
  // one red cell (nu = 0.64, Skalak C = 200, the paper's Ca) at the origin of unbounded shear: by
  // symmetry its centroid stays there. p = 6, ROS2 at dt = 0.01 for half a strain unit. The scene
  // resolves upsample to 3 for such a membrane; with upsample = 2 the loads alias and the cell
  // swims off, at p = 8 and 10 within two strain units: at p = 6 by 1.0 R at t = 0.25, or its
  // volume runs away by t = 0.14 (which of the two depends on round-off, on the CPU's vector
  // instructions: the aliased run is unstable either way). (p = 6 is
  // too coarse for this cell even at upsample 3, where the asymmetry grows slowly: a short check of
  // the default; docs/membrane.md has the p = 8 runs.)
  const std::string cell =
      "[[cell]]\nmodel = \"rbc\"\nreduced_volume = 0.64\nlaw = \"skalak\"\nC = 200.0\nCa = 0.15\n"
      "bending = 0.0024\naxis = [1.0, 0.0, 0.0]\n";
  auto drift = [&](const std::string& numerics, double& volume_error) {
    const scene::Scene s =
        scene::parse_scene(cell + "[numerics]\np = 6\nintegrator = \"ros2\"\ndt = 0.01\n" + numerics, "stiff.toml");
    scene::RunModel m = scene::build(s, PETSC_COMM_SELF);
    solver::Simulation sim(*m.model, m.initial, scene::simulation_options(s), m.linear.get());
    const sh::ShTransform tp(s.numerics.p);
    while (sim.time() < 0.5 - 1e-9) sim.step(0.5);
    volume_error = std::abs(sim.drift()[0].volume_error);
    return surface::Surface(tp, sim.shapes()[0]).centroid().norm();
  };
  double dv3 = 0, dv2 = 0, d2 = 0;
  const double d3 = drift("", dv3);
  std::string failed;
  try {
    d2 = drift("upsample = 2\n", dv2);
  } catch (const std::exception& e) {
    failed = e.what();
  }
  INFO("centroid moved " << d3 << " R at the default upsample, " << d2 << " R at 2; volume errors " << dv3 << ", "
                         << dv2 << "; at 2: " << failed);
  CHECK(scene::parse_scene(cell, "stiff.toml").numerics.upsample == 3);
  CHECK(d3 < 1e-6);
  CHECK(dv3 < 1e-4);
  CHECK((d2 > 0.1 || failed.find("went unstable") != std::string::npos));
}

TEST_CASE("A capsule at the paper's Ca with bending converges in p through its swinging", "[solver][hard]") {
  // The paper's capsule (reduced volume 0.98, Ca = 0.15 in G_s units, neo-Hookean here) in
  // unbounded shear swings, D between 0.11 and 0.36. Without bending its membrane buckles where
  // its tensions turn compressive, and D at t = 12 comes out 0.3178, 0.3159, 0.3089, 0.3058 at
  // p = 6, 8, 10, 12; with the reduced bending modulus 2.4e-3 it is 0.326472, 0.326358, 0.326281
  // and 0.326281 (docs/membrane.md, "Bending and convergence").
  // data/scenes/capsule-bending.toml, the scene of those numbers, at order p
  std::ifstream in(std::string(BICS_SOURCE_DIR) + "/data/scenes/capsule-bending.toml");
  REQUIRE(in);
  std::stringstream scene;
  scene << in.rdbuf();
  auto D_at_12 = [&](int p) {
    return run(std::regex_replace(scene.str(), std::regex("\np = [0-9]+"), "\np = " + std::to_string(p)), 12.0).D_last;
  };
  const double D6 = D_at_12(6), D8 = D_at_12(8), D10 = D_at_12(10);
  INFO("D at t = 12: " << D6 << ", " << D8 << ", " << D10 << " at p = 6, 8, 10");
  CHECK(std::abs(D10 - 0.3263) < 1e-3);  // and without bending 0.3089
  CHECK(std::abs(D8 - D10) < 2e-4);      // measured 7.7e-5; without bending 7.0e-3
  CHECK(std::abs(D6 - D10) < 5e-4);      // measured 1.9e-4; without bending 8.9e-3
}
