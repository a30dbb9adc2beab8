// A wall-bounded run differs from a free-space run only by the kernel object: a drop in shear next
// to one wall (Blake's kernel) migrates away from it, while in free space it does not move across
// the streamlines.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "bics/kernels/blake.hpp"
#include "bics/kernels/two_wall.hpp"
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

TEST_CASE("Drop next to a wall migrates away from it, in free space it does not", "[solver][walls][slow]") {
  double vw = 0, vf = 0;
  const double wall = drift_across(kernels::BlakeKernel(0.0, 1), &vw);
  const double free = drift_across(kernels::FreeSpaceKernel(), &vf);
  INFO("lateral displacement after one strain unit: one wall " << wall << ", free space " << free);
  CHECK(wall > 1e-3);
  CHECK(std::abs(free) < 1e-9);
  CHECK(vw < 1e-5);
  CHECK(vf < 1e-5);
}

TEST_CASE("Rigid sphere approaching a wall: Brenner's exact drag (1961)", "[solver][walls][validation]") {
  // F/(6 pi mu a U) = 3.0361 at h/a = 1.5431 and 1.4129 at h/a = 3.7622 (docs/theory.md section 10)
  const int p = 16;
  kernels::BlakeKernel kernel(0.0, 1);
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  solver::VelocitySolver vs(kernel, {0.0}, d, PETSC_COMM_SELF);
  const sh::ShVector zero{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
  for (auto [h, brenner] : {std::pair{1.5431, 3.0361}, std::pair{3.7622, 1.4129}}) {
    const Eigen::Vector3d F(-1.0, 0.0, 0.0);  // towards the wall
    const sh::ShVector x = surface::shapes::sphere(p, 1.0, Eigen::Vector3d(h, 0, 0));
    const kernels::Points u = vs.solve({x}, {zero}, std::vector<solver::Body>{solver::Body::rigid_particle(F)})[0];
    const double Ux = u.col(0).mean();  // a rigid translation: the same at every point
    const double lambda = F.norm() / (6 * std::numbers::pi * std::abs(Ux));
    INFO("h/a = " << h << ": drag ratio " << lambda << " (Brenner " << brenner << "), GMRES " << vs.last_iterations());
    CHECK(lambda == Approx(brenner).epsilon(5e-3));
    CHECK(Ux < 0);
    CHECK(u.col(1).cwiseAbs().maxCoeff() < 1e-8);
  }
}

TEST_CASE("A drop with viscosity contrast next to a wall: the double layer of the one-wall kernel in GMRES",
          "[solver][walls]") {
  const int p = 8;
  kernels::BlakeKernel kernel(0.0, 1);
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  solver::VelocitySolver vs(kernel, {1.0}, d, PETSC_COMM_SELF);
  const sh::ShVector x = surface::shapes::sphere(p, 1.0, Eigen::Vector3d(1.8, 0, 0));
  membrane::Membrane m(x, 2 * p);
  m.add(std::make_unique<membrane::SurfaceTensionLaw>(5.0));
  const sh::ShVector f = m.load(surface::shapes::smoothly_deformed(x, 0.05));
  const auto u1 = vs.solve({x}, {f}, std::vector<double>{1.0})[0];
  CHECK(vs.last_iterations() == 0);
  const auto u3 = vs.solve({x}, {f}, std::vector<double>{3.0})[0];
  INFO("GMRES iterations " << vs.last_iterations());
  CHECK(vs.last_iterations() > 0);
  CHECK(vs.last_iterations() < 30);
  CHECK((u3 - u1).cwiseAbs().maxCoeff() > 1e-3);  // the contrast changes the flow
}

TEST_CASE("Rigid sphere translating along the mid-plane between two walls: Faxen's drag",
          "[solver][walls][validation]") {
  // References (docs/theory.md section 10, docs/walls.md): Faxen's series
  //   F/(6 pi mu a U) = 1/(1 - 1.004 s + 0.418 s^3 + 0.21 s^4 - 0.169 s^5), s = a/l, l = W/2,
  // and the expansion exact through s^5 from the exact kernel (kernels::midplane_drag_expansion:
  // Faxen's law at both ends of the regular part), which has no s^4 term: at the mid-plane the
  // reflected flow has no strain or vorticity at the centre. The solver must agree with the
  // expansion up to its s^6 remainder.
  const int p = 8;  // p = 12 gives the same ratios to six digits
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  const sh::ShVector zero{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
  std::vector<double> diff;
  for (double s : {0.2, 0.4}) {
    const double W = 2.0 / s;  // a = 1
    kernels::TwoWallTable::Options o;
    o.tol = 1e-6;
    kernels::TwoWallKernel kernel(W, o);
    solver::VelocitySolver vs(kernel, {0.0}, d, PETSC_COMM_SELF);
    const Eigen::Vector3d F(0.0, 0.0, 1.0);
    const sh::ShVector x = surface::shapes::sphere(p, 1.0, Eigen::Vector3d::Zero());
    const kernels::Points u = vs.solve({x}, {zero}, std::vector<solver::Body>{solver::Body::rigid_particle(F)})[0];
    const double Uz = u.col(2).mean();
    const double ratio = F.norm() / (6 * std::numbers::pi * Uz);
    const double inv_faxen = 1.0 - 1.004 * s + 0.418 * std::pow(s, 3) + 0.21 * std::pow(s, 4) - 0.169 * std::pow(s, 5);
    const double expansion = kernels::midplane_drag_expansion(kernels::TwoWallKernel(W), 1.0);
    INFO("a/l = " << s << ": drag ratio " << ratio << ", expansion through s^5 " << expansion << ", Faxen "
                  << 1 / inv_faxen << ", GMRES " << vs.last_iterations());
    // measured: +0.003 % and +0.16 % from the expansion; +0.05 % and +1.0 % from Faxen
    CHECK(ratio == Approx(expansion).epsilon(5e-3));
    if (s < 0.3) CHECK(ratio == Approx(1 / inv_faxen).epsilon(5e-3));
    // Faxen's series differs from the expansion by its s^4 term (and the rounding of 1.00412 to
    // 1.004): 3e-5 and 6e-5 in 1/f without it, against 3.4e-4 and 5.4e-3 with it
    CHECK(std::abs(inv_faxen - 0.21 * std::pow(s, 4) - 1 / expansion) < 1e-4);
    CHECK(u.col(0).cwiseAbs().maxCoeff() < 1e-6);  // no migration at the mid-plane
    diff.push_back(1 / expansion - 1 / ratio);
  }
  CHECK_THROWS_WITH(kernels::midplane_drag_expansion(kernels::TwoWallKernel(2.0), 1.0),
                    Catch::Contains("sphere radius must lie in (0, W/2)"));
  const double order = std::log2(diff[1] / diff[0]);
  INFO("1/f: expansion minus solver " << diff[0] << ", " << diff[1] << ": order " << order);
  CHECK(diff[0] > 0);
  CHECK(order > 5.0);  // the s^6 remainder (with higher terms: 5.5 between s = 0.2 and 0.4)
  CHECK(order < 7.0);
}

namespace {
// Three deformed, loaded capsules between walls W = 2.9 apart (two close together, one beside them)
void three_capsules(int p, std::vector<sh::ShVector>& x, std::vector<sh::ShVector>& f) {
  const Eigen::Vector3d c[3] = {{0.1, 0.0, -1.5}, {-0.08, 0.4, 1.6}, {0.0, 3.0, 0.0}};
  for (int k = 0; k < 3; ++k) {
    const sh::ShVector x0 = surface::shapes::sphere(p, 1.0, c[k]);
    membrane::Membrane m(x0, 2 * p);
    m.add(std::make_unique<membrane::NeoHookeanLaw>(1.0 / 0.15));
    x.push_back(surface::shapes::smoothly_deformed(x0, 0.08 + 0.03 * k));
    f.push_back(m.load(x.back()));
  }
}
}  // namespace

TEST_CASE("The smooth part of the two-wall kernel on a coarser grid (q_wall)", "[solver][walls][slow]") {
  // The smooth part (G minus the Stokeslet and both walls' Blake images) evaluated from sources on
  // the order-p grid at targets on the order-q_wall grid and brought back by its expansion: the
  // difference from the order-p grid falls as q_wall grows, and q_wall = p is the default exactly.
  kernels::TwoWallTable::Options o;
  o.tol = 1e-6;
  const kernels::TwoWallKernel kernel(2.9, o);
  auto solve = [&](int p, int q_wall, double lambda, int ncells, int* its = nullptr) {
    std::vector<sh::ShVector> x, f;
    three_capsules(p, x, f);
    x.resize(ncells), f.resize(ncells);
    solver::Discretization d;
    d.p = p;
    d.q_smooth = d.q_singular = 2 * p;
    d.q_wall = q_wall;
    solver::VelocitySolver vs(kernel, {1.0}, d, PETSC_COMM_SELF);
    auto u = vs.solve(x, f, std::vector<double>(ncells, lambda));
    if (its) *its = vs.last_iterations();
    return u;
  };
  auto diff = [](const std::vector<kernels::Points>& a, const std::vector<kernels::Points>& b, bool mean) {
    double e = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
      e = std::max(e, mean ? (a[k].colwise().mean() - b[k].colwise().mean()).cwiseAbs().maxCoeff()
                           : (a[k] - b[k]).cwiseAbs().maxCoeff());
    return e;
  };
  {
    const auto ref = solve(8, 0, 1.0, 3);
    CHECK(diff(solve(8, 8, 1.0, 3), ref, false) == 0.0);
    const double e7 = diff(solve(8, 7, 1.0, 3), ref, false), e6 = diff(solve(8, 6, 1.0, 3), ref, false);
    const auto u5 = solve(8, 5, 1.0, 3);
    const double e5 = diff(u5, ref, false);
    INFO("p = 8, |u| up to 1.6: largest velocity difference at q_wall = 7, 6, 5: " << e7 << ", " << e6 << ", " << e5);
    CHECK(e7 < e6);
    CHECK(e6 < e5);
    CHECK(e6 < 1e-4);  // measured 4.8e-5 (cell mean 8.0e-8), against 5e-4 between p = 8 and 12
    // the cells' mean velocities keep the sources' force and stresslet (sources on the order-p
    // grid): measured 3.1e-7 at q_wall = 5 (1.4e-4 with the sources truncated to degree 5)
    CHECK(diff(u5, ref, true) < 1e-6);
  }
  {  // viscosity contrast: the double layer's smooth part in GMRES
    int it0 = 0, it1 = 0;
    const auto ref = solve(4, 0, 3.0, 2, &it0);
    const double e = diff(solve(4, 3, 3.0, 2, &it1), ref, false);
    INFO("p = 4, lambda = 3: q_wall = 3 changes the velocities by " << e << "; GMRES " << it0 << ", " << it1);
    CHECK(e > 0.0);
    CHECK(e < 5e-3);
    CHECK(std::abs(it1 - it0) <= 1);
  }
  solver::Discretization d;
  d.p = 6;
  d.q_wall = 7;
  CHECK_THROWS_WITH(solver::VelocitySolver(kernel, {1.0}, d, PETSC_COMM_SELF),
                    Catch::Contains("smooth wall part's order must lie in [2, p]"));
}
