// bics accuracy quadrature
//
// The on-surface (singular) single and double layers versus p, and their cost. Shapes: the
// ellipsoid (1, 0.8, 0.6) and the RBC (nu = 0.64); density g(x) = (1 + 0.3 y, sin x, z^2/2).
// The velocity at the grid points is analyzed and evaluated at 12 fixed (theta, phi); error = the
// largest distance to the same with p = 40 (rotated grid q = 2p there). Cases name the rotated
// grid: "q=p" or "q=2p". seconds: one layer potential at all p-grid points (three components).
#include <cmath>
#include <functional>

#include "bics/quadrature/singular.hpp"
#include "bics/quadrature/sources.hpp"
#include "bics/surface/shapes.hpp"
#include "commands.hpp"
#include "table.hpp"

namespace bics::app {

int accuracy_quadrature(const Args& args) {
  namespace shapes = surface::shapes;
  StudyOptions opt;
  if (!parse_study_options(
          args, "quadrature",
          "The on-surface (singular) single and double layers of an ellipsoid and the RBC versus p, with the rotated "
          "grid of order p or 2p, against p = 40, and the seconds of one layer potential at all grid points.",
          24, 8, 36, opt))
    return 0;
  auto g = [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(1.0 + 0.3 * x.y(), std::sin(x.x()), 0.5 * x.z() * x.z());
  };
  const std::vector<std::pair<std::string, std::function<sh::ShVector(int)>>> cells = {
      {"ellipsoid", [](int p) { return shapes::ellipsoid(p, 1.0, 0.8, 0.6); }},
      {"rbc", [](int p) { return shapes::rbc_reference(p, 0.64); }}};
  AccuracyTable table(opt.csv);
  for (const auto& [cell, make] : cells) {
    for (bool dl : {false, true}) {
      // velocity coefficients and the cost of one evaluation at order p, rotated order q
      auto velocity = [&](int p, int q, double* seconds) {
        sh::ShTransform tr(p);
        const surface::Surface s(tr, make(p));
        sh::GridVector f = s.position();
        for (Eigen::Index j = 0; j < f[0].size(); ++j) {
          const Eigen::Vector3d v = g({s.position()[0](j), s.position()[1](j), s.position()[2](j)});
          for (int c = 0; c < 3; ++c) f[c](j) = v[c];
        }
        const sh::ShVector fc = tr.analyze(f);
        const quadrature::SingularQuadrature sq(p, q);
        auto eval = [&] { return dl ? sq.double_layer(s, fc) : sq.single_layer(s, fc); };
        const quadrature::Points u = eval();
        if (seconds) *seconds = best_seconds([&] { eval(); }, 2);
        return tr.analyze(quadrature::to_grid(u, tr.grid().nlat(), tr.grid().nlon()));
      };
      const sh::ShVector ref = velocity(40, 80, nullptr);
      for (int qf : {1, 2}) {
        for (int p = 8; p <= opt.pmax; p += 4) {
          double secs = 0;
          const sh::ShVector u = velocity(p, qf * p, &secs);
          double e = 0, scale = 0;
          for (double t : {0.2, 1.0, 1.6, 2.5})
            for (double ph : {0.3, 2.0, 4.4}) {
              e = std::max(e, (sh::evaluate(u, t, ph) - sh::evaluate(ref, t, ph)).norm());
              scale = std::max(scale, sh::evaluate(ref, t, ph).norm());
            }
          table.add(
              {cell + (qf == 1 ? ":q=p" : ":q=2p"), dl ? "double-layer" : "single-layer", double(p), scale, e, secs});
        }
      }
    }
  }
  return 0;
}

}  // namespace bics::app
