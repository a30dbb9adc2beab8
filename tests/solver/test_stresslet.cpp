// The stresslet diagnostic against the far field it defines (for a force density on a sphere with
// no net force or torque, the single layer far away is -(3/8 pi) r_i r_j r_k S_jk/r^5), and the
// wall lift it predicts for a capsule far from a wall (docs/theory.md section 7).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "bics/diagnostics/shape.hpp"
#include "bics/kernels/kernel.hpp"
#include "bics/quadrature/sources.hpp"
#include "bics/scene/build.hpp"
#include "bics/sh/transform.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;

TEST_CASE("Stresslet: Batchelor's sign and normalization from the far field of the single layer", "[diagnostics]") {
  const int p = 12;
  const sh::ShTransform t(p);
  const Eigen::Vector3d c(0.3, -0.2, 0.5);
  const surface::Surface s(t, surface::shapes::sphere(p, 1.0, c));
  // f = (z, 0, x) about the center: no net force and, on a sphere, no torque
  const sh::GridVector f{s.position()[2].array() - c[2], s.position()[0].array() * 0.0, s.position()[0].array() - c[0]};
  const Eigen::Matrix3d S = diagnostics::stresslet(s, f);
  CHECK(std::abs(S.trace()) < 1e-12);
  // f pushes the fluid outwards along x = z, the extensional axis of u = x e_z: the opposite of a
  // rigid sphere resisting the strain (whose S_xz > 0), and S_xz = -(4 pi/3) a^3 exactly here
  CHECK(S(0, 2) == Approx(-4.0 * std::numbers::pi / 3.0).epsilon(1e-10));
  // far field by the smooth rule
  const quadrature::SurfaceSources src = quadrature::surface_sources(s);
  const kernels::Points q = quadrature::weighted(quadrature::to_points(f), src.w);
  for (const Eigen::Vector3d& dir :
       {Eigen::Vector3d(1, 0, 1).normalized(), Eigen::Vector3d(0.3, 0.9, -0.2).normalized()}) {
    const double r = 200.0;
    const Eigen::Vector3d x = c + r * dir;
    const Eigen::Vector3d u = kernels::stokeslet_sum(x, src.x, q) / (8.0 * std::numbers::pi);
    Eigen::Vector3d far = Eigen::Vector3d::Zero();
    const Eigen::Vector3d d = x - c;
    const double rr = d.norm();
    for (int i = 0; i < 3; ++i)
      far[i] = -3.0 / (8.0 * std::numbers::pi) * d[i] * (d.transpose() * S * d)(0) / std::pow(rr, 5);
    INFO("u = " << u.transpose() << ", stresslet far field " << far.transpose());
    CHECK((u - far).norm() < 1e-3 * far.norm());
  }
}

namespace {
// Mean S_xx and the slope of the centroid's x over t in [2, 4] of a one-capsule scene.
std::pair<double, double> lift_run(const std::string& text, double* h_mean) {
  const scene::Scene s = scene::parse_scene(text, "lift.toml");
  scene::RunModel m = scene::build(s, PETSC_COMM_SELF);
  solver::Simulation sim(*m.model, m.initial, scene::simulation_options(s));
  const sh::ShTransform tp(s.numerics.p);
  std::vector<double> t, x, sxx;
  while (sim.time() < 4.0 - 1e-9) {
    sim.step();
    if (sim.time() < 2.0 - 1e-9) continue;
    const surface::Surface sf(tp, sim.shapes()[0]);
    t.push_back(sim.time());
    x.push_back(sf.centroid().x());
    sxx.push_back(diagnostics::stresslet(sf, tp.synthesize(m.model->loads(sim.shapes())[0]))(0, 0));
  }
  double tm = 0, xm = 0, sm = 0, num = 0, den = 0;
  const double n = double(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) tm += t[i] / n, xm += x[i] / n, sm += sxx[i] / n;
  for (std::size_t i = 0; i < t.size(); ++i) num += (t[i] - tm) * (x[i] - xm), den += (t[i] - tm) * (t[i] - tm);
  *h_mean = xm;
  return {sm, num / den};
}
}  // namespace

TEST_CASE("Capsule lift far from a wall: -9 S_xx/(64 pi h^2) with the stresslet measured in unbounded shear",
          "[solver][walls][validation]") {
  const std::string cell =
      "[[cell]]\nmodel = \"capsule\"\nreduced_volume = 0.98\nlaw = \"neo-hookean\"\nCa = 0.15\naxis = [0.0, 0.0, 1.0]\n"
      "center = [6.0, 0.0, 0.0]\n[numerics]\np = 6\nupsample = 2\ndt = 0.02\n";
  double h_free = 0, h = 0;
  const double sxx = lift_run(cell, &h_free).first;
  const double v = lift_run("[domain]\nwalls = \"one\"\nwall = 0.0\n" + cell, &h).second;
  const double theory = -9.0 * sxx / (64.0 * std::numbers::pi * h * h);
  INFO("S_xx = " << sxx << "; h = " << h << ": lift " << v << ", theory " << theory << " (ratio " << v / theory << ")");
  CHECK(sxx < 0);
  CHECK(v == Approx(theory).epsilon(0.05));  // 1.055, 1.036, 1.026, 1.021 at h = 3, 4, 6, 8 (docs/validation.md)
}
