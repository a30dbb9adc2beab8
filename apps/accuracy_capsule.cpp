// bics accuracy capsule
//
// What a digit of accuracy costs in a capsule run. An initially spherical neo-Hookean capsule,
// Ca = 0.05 (G_s = 20), lambda = 1, in unbounded shear from rest to t = 0.3. Errors at t = 0.3:
// of the Taylor deformation D and of the shape (largest distance between the surfaces, seen on
// the grid of order 24), against a finer reference:
//   versus p:  p = 6 ... pmax, Heun, dt = 0.0015, against p = 16 (pmax < 16) or pmax + 4;
//   versus dt: p = 8, Heun and RK4, dt = 0.004 ... 0.0005, against RK4 with dt = 0.00025.
// seconds: wall time per time step.
#include <chrono>
#include <cmath>

#include "bics/diagnostics/shape.hpp"
#include "bics/solver/model.hpp"
#include "bics/surface/shapes.hpp"
#include "commands.hpp"
#include "table.hpp"

namespace bics::app {

namespace {
struct RunResult {
  sh::ShVector x;
  double D, seconds_per_step;
};

RunResult run_capsule(int p, double dt, solver::RkScheme scheme) {
  const double Ca = 0.05, T = 0.3;
  kernels::FreeSpaceKernel kernel;
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  solver::VelocitySolver vs(kernel, {1.0}, d, PETSC_COMM_SELF);
  std::vector<solver::CellSpec> cells(1);
  const sh::ShVector x0 = surface::shapes::sphere(p);
  cells[0].membrane = std::make_unique<membrane::Membrane>(x0, 2 * p);
  cells[0].membrane->add(std::make_unique<membrane::NeoHookeanLaw>(1.0 / Ca));
  solver::CellModel model(vs, std::move(cells));
  std::vector<sh::ShVector> x{x0};
  const int n = int(std::lround(T / dt));
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < n; ++s)
    solver::rk_step(
        scheme, [&](double, const std::vector<sh::ShVector>& y) { return model.velocity(y); }, s * dt, dt, x);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n;
  sh::ShTransform tp(p);
  const surface::Surface s(tp, x[0]);
  if (!std::isfinite(s.volume()))
    throw Error("capsule run went unstable (p = " + std::to_string(p) + ", dt = " + std::to_string(dt) + ")");
  return {x[0], diagnostics::taylor_deformation(s).D, secs};
}

double shape_distance(const sh::ShVector& a, const sh::ShVector& b) {
  const sh::ShTransform t(24);
  const sh::GridVector ga = t.synthesize(sh::resample(a, 24)), gb = t.synthesize(sh::resample(b, 24));
  return ((ga[0] - gb[0]).square() + (ga[1] - gb[1]).square() + (ga[2] - gb[2]).square()).sqrt().maxCoeff();
}
}  // namespace

int accuracy_capsule(const Args& args) {
  StudyOptions opt;
  if (!parse_study_options(
          args, "capsule",
          "A capsule in shear versus p and dt: its deformation against the finest run, and the seconds per step.", 12,
          6, 20, opt))
    return 0;
  AccuracyTable table(opt.csv);
  {
    const RunResult ref = run_capsule(std::max(16, opt.pmax + 4), 0.0015, solver::RkScheme::Heun2);
    for (int p = 6; p <= opt.pmax; p += 2) {
      const RunResult r = run_capsule(p, 0.0015, solver::RkScheme::Heun2);
      table.add({"capsule-nh:p", "D", double(p), r.D, std::abs(r.D - ref.D), r.seconds_per_step});
      table.add({"capsule-nh:p", "shape", double(p), r.D, shape_distance(r.x, ref.x), r.seconds_per_step});
    }
  }
  {
    const RunResult ref = run_capsule(8, 0.00025, solver::RkScheme::Classic4);
    for (auto [name, scheme] : {std::pair{"capsule-nh:dt-heun2", solver::RkScheme::Heun2},
                                std::pair{"capsule-nh:dt-rk4", solver::RkScheme::Classic4}}) {
      for (double dt : {0.004, 0.002, 0.001, 0.0005}) {
        const RunResult r = run_capsule(8, dt, scheme);
        table.add({name, "D", dt, r.D, std::abs(r.D - ref.D), r.seconds_per_step});
        table.add({name, "shape", dt, r.D, shape_distance(r.x, ref.x), r.seconds_per_step});
      }
    }
  }
  return 0;
}

}  // namespace bics::app
