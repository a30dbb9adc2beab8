// Drops in unbounded shear against small-deformation theory (docs/theory.md section 10): Taylor (1934),
// D = Ca (19 lambda + 16)/(16 lambda + 16), angle pi/4 - Ca (2 lambda + 3)(19 lambda + 16)/(80 (lambda + 1)).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "bics/diagnostics/shape.hpp"
#include "bics/solver/model.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;
constexpr double pi = std::numbers::pi;

namespace {
struct DropResult {
  double D, angle, volume_error;
  int max_iterations;
};

// A drop of unit radius, Ca = mu gamma_dot a/sigma, sheared from rest to time T (about ten
// relaxation times) with Heun's method.
DropResult run_drop(double Ca, double lambda, int p, double dt, double T) {
  kernels::FreeSpaceKernel kernel;
  solver::Discretization d;
  d.p = p;
  d.q_smooth = 2 * p;
  d.q_singular = 2 * p;
  solver::VelocitySolver vs(kernel, {1.0}, d, PETSC_COMM_SELF);
  std::vector<solver::CellSpec> cells(1);
  const sh::ShVector x0 = surface::shapes::sphere(p);
  cells[0].membrane = std::make_unique<membrane::Membrane>(x0, 2 * p);
  cells[0].membrane->add(std::make_unique<membrane::SurfaceTensionLaw>(1.0 / Ca));
  cells[0].body = solver::Body::fluid(lambda);
  solver::CellModel model(vs, std::move(cells));
  std::vector<sh::ShVector> x{x0};
  int its = 0;
  const int n = int(std::lround(T / dt));
  for (int s = 0; s < n; ++s) {
    solver::rk_step(
        solver::RkScheme::Heun2,
        [&](double, const std::vector<sh::ShVector>& y) {
          auto u = model.velocity(y);
          its = std::max(its, model.last_iterations());
          return u;
        },
        s * dt, dt, x);
  }
  sh::ShTransform tp(p);
  const surface::Surface s(tp, x[0]);
  const auto td = diagnostics::taylor_deformation(s);
  return {td.D, td.angle, std::abs(s.volume() / (4 * pi / 3) - 1), its};
}
void check_taylor(double Ca, double lambda, const DropResult& r) {
  const double D = Ca * (19 * lambda + 16) / (16 * lambda + 16);
  const double angle = pi / 4 - Ca * (2 * lambda + 3) * (19 * lambda + 16) / (80 * (lambda + 1));
  INFO("D = " << r.D << " (Taylor " << D << "), angle = " << r.angle << " (Taylor " << angle << ")");
  CHECK(std::abs(r.D - D) < 0.02 * D);
  CHECK(std::abs(r.angle - angle) < 0.02 * angle);
  CHECK(r.volume_error < 1e-6);
}
}  // namespace

TEST_CASE("Drop in shear, lambda = 1, Ca = 0.02: Taylor's D and angle within 2%", "[solver][validation]") {
  const double Ca = 0.02, lambda = 1.0;
  const DropResult r = run_drop(Ca, lambda, 8, 0.005, 0.4);  // relaxation time 0.044
  check_taylor(Ca, lambda, r);   // measured: D 0.0218764 vs 0.021875, angle 0.763507 vs 0.763523
  CHECK(r.max_iterations == 0);  // lambda = 1: explicit, no GMRES
}

TEST_CASE("Drop in shear, lambda = 5, Ca = 0.02: Taylor's D and angle within 2%", "[solver][validation]") {
  const double Ca = 0.02, lambda = 5.0;
  const DropResult r = run_drop(Ca, lambda, 8, 0.012, 1.2);  // relaxation time 0.12
  check_taylor(Ca, lambda, r);  // measured: D 0.0229984 vs 0.023125 (O(Ca^2) off), angle 0.725636 vs 0.725273
  CHECK(r.max_iterations > 0);
  CHECK(r.max_iterations <= 15);
}
