// bics accuracy drag
//
// What the wall kernels cost and deliver through the full solver: a rigid sphere (radius 1)
// translating along the mid-plane between two walls, a/l = 0.1 ... 0.5 (l = W/2), drag ratio
// F/(6 pi mu a U) from the boundary-integral solver (fast kernel at tolerance 1e-8, p = 4 ... pmax)
// against the expansion exact through (a/l)^5 (kernels::midplane_drag_expansion on the exact
// kernel), and Faxen's series (docs/theory.md section 10) against the same expansion. error: relative difference
// from the expansion; seconds: one solve (solver rows) or one expansion (exact kernel).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "bics/kernels/two_wall.hpp"
#include "bics/solver/velocity.hpp"
#include "bics/surface/shapes.hpp"
#include "commands.hpp"
#include "table.hpp"

namespace bics::app {

int accuracy_drag(const Args& args) {
  StudyOptions opt;
  if (!parse_study_options(args, "drag",
                           "A rigid sphere on the mid-plane between two walls through the solver, a/l = 0.1 ... 0.5, p "
                           "= 4 ... pmax, against the expansion exact through (a/l)^5 and Faxen's series.",
                           8, 4, 16, opt))
    return 0;
  AccuracyTable table(opt.csv);
  using clock = std::chrono::steady_clock;
  for (double s : {0.1, 0.2, 0.3, 0.4, 0.5}) {
    const double W = 2.0 / s;
    char name[32];
    std::snprintf(name, sizeof name, "drag:a/l=%.1f", s);
    auto t0 = clock::now();
    const double ref = kernels::midplane_drag_expansion(kernels::TwoWallKernel(W), 1.0);
    table.add({name, "expansion-s5", s, ref, 0.0, std::chrono::duration<double>(clock::now() - t0).count()});
    const double faxen =
        1.0 / (1.0 - 1.004 * s + 0.418 * std::pow(s, 3) + 0.21 * std::pow(s, 4) - 0.169 * std::pow(s, 5));
    table.add({name, "faxen-series", s, faxen, std::abs(faxen / ref - 1.0), 0.0});
    kernels::TwoWallTable::Options o;
    o.tol = 1e-8;
    const kernels::TwoWallKernel kernel(W, o);
    for (int p = 4; p <= opt.pmax; p += 2) {
      solver::Discretization d;
      d.p = p;
      d.q_smooth = d.q_singular = 2 * p;
      const sh::ShVector zero{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
      solver::VelocitySolver vs(kernel, {0.0}, d, PETSC_COMM_SELF);
      const sh::ShVector x = surface::shapes::sphere(p, 1.0, Eigen::Vector3d::Zero());
      t0 = clock::now();
      const kernels::Points u =
          vs.solve({x}, {zero}, std::vector<solver::Body>{solver::Body::rigid_particle(Eigen::Vector3d(0, 0, 1))})[0];
      const double secs = std::chrono::duration<double>(clock::now() - t0).count();
      const double f = 1.0 / (6 * std::numbers::pi * u.col(2).mean());
      table.add({name, "solver:p", double(p), f, std::abs(f / ref - 1.0), secs});
    }
  }
  return 0;
}

}  // namespace bics::app
