// bics accuracy wall-grid
//
// What the grid of the two-wall kernel's smooth part costs and changes (numerics.wall_order):
// three deformed, loaded capsules between walls W = 2.9 apart (two 3.1 R apart along the flow,
// one beside them; lambda = 1, fast kernel at 1e-6), velocities with the smooth part summed on
// the order-q grid, q = p ... p - 3, against q = p, for p = 6 ... pmax. error: the largest
// velocity difference (the shear velocity at the walls is 1.45) and, as "cell-mean", that of the
// cells' mean velocities; seconds: one solve (the best of three). Last for each p, "no-walls": the
// same solve with the free-space kernel (what a run without walls costs), its error column the
// walls' own effect (the largest difference from the q = p velocities).
#include "bics/kernels/two_wall.hpp"
#include "bics/membrane/law.hpp"
#include "bics/membrane/membrane.hpp"
#include "bics/solver/velocity.hpp"
#include "bics/surface/shapes.hpp"
#include "commands.hpp"
#include "table.hpp"

namespace bics::app {

int accuracy_wall_grid(const Args& args) {
  StudyOptions opt;
  if (!parse_study_options(args, "wall-grid",
                           "Three capsules between two walls: the smooth wall part summed on grids of order p ... p - "
                           "3 (numerics.wall_order), the velocity change and the seconds.",
                           8, 6, 12, opt))
    return 0;
  AccuracyTable table(opt.csv);
  kernels::TwoWallTable::Options o;
  o.tol = 1e-6;
  const kernels::TwoWallKernel kernel(2.9, o);
  const Eigen::Vector3d centre[3] = {{0.1, 0.0, -1.5}, {-0.08, 0.4, 1.6}, {0.0, 3.0, 0.0}};
  for (int p = 6; p <= opt.pmax; p += 2) {
    std::vector<sh::ShVector> x, f;
    for (int k = 0; k < 3; ++k) {
      const sh::ShVector x0 = surface::shapes::sphere(p, 1.0, centre[k]);
      membrane::Membrane m(x0, 2 * p);
      m.add(std::make_unique<membrane::NeoHookeanLaw>(1.0 / 0.15));
      x.push_back(surface::shapes::smoothly_deformed(x0, 0.08 + 0.03 * k));
      f.push_back(m.load(x.back()));
    }
    std::vector<kernels::Points> ref;
    for (int q = p; q >= p - 3; --q) {
      solver::Discretization d;
      d.p = p;
      d.q_smooth = d.q_singular = 2 * p;
      d.q_wall = q;
      solver::VelocitySolver vs(kernel, {1.0}, d, PETSC_COMM_SELF);
      std::vector<kernels::Points> u;
      const double secs = best_seconds([&] { u = vs.solve(x, f, std::vector<double>(3, 1.0)); }, 3);
      if (q == p) ref = u;
      double e = 0, em = 0;
      for (int k = 0; k < 3; ++k) {
        e = std::max(e, (u[k] - ref[k]).cwiseAbs().maxCoeff());
        em = std::max(em, (u[k].colwise().mean() - ref[k].colwise().mean()).cwiseAbs().maxCoeff());
      }
      const std::string name = "wall-grid:p=" + std::to_string(p);
      table.add({name, "velocity", double(q), double(q), e, secs});
      table.add({name, "cell-mean", double(q), double(q), em, secs});
    }
    {
      solver::Discretization d;
      d.p = p;
      d.q_smooth = d.q_singular = 2 * p;
      const kernels::FreeSpaceKernel free_space;
      solver::VelocitySolver vs(free_space, {1.0}, d, PETSC_COMM_SELF);
      std::vector<kernels::Points> u;
      const double secs = best_seconds([&] { u = vs.solve(x, f, std::vector<double>(3, 1.0)); }, 3);
      double e = 0;
      for (int k = 0; k < 3; ++k) e = std::max(e, (u[k] - ref[k]).cwiseAbs().maxCoeff());
      table.add({"wall-grid:p=" + std::to_string(p), "no-walls", double(p), double(p), e, secs});
    }
  }
  return 0;
}

}  // namespace bics::app
