// bics accuracy surface
//
// Spectral accuracy of the surface geometry versus the order p, and what it costs:
//   ellipsoid         axes (1, 0.8, 0.6), parametrized (a sin t cos f, b sin t sin f, c cos t):
//                     exact position, so the errors are those of the Gauss quadrature;
//   ellipsoid-radial  the same ellipsoid as x = r(t, f) u: representation and quadrature errors;
//   rbc               RBC reference shape (Evans-Fung, nu = 0.64), against p = 64;
//   rbc-deformed      the RBC under the smooth map x -> x + 0.1 (sin 2y, sin 2z, sin 2x), against p = 64.
// Quantities: area, volume (relative errors), mean curvature (max-norm error over the grid of
// order 64, from the order-p coefficients), Gauss-Bonnet (int K dA - 4 pi), and the wall time of
// one geometry evaluation (Surface construction on the grid of order p).
#include <cmath>
#include <numbers>

#include "bics/surface/shapes.hpp"
#include "bics/surface/surface.hpp"
#include "bics/util/error.hpp"
#include "commands.hpp"
#include "table.hpp"

namespace bics::app {

namespace {

using surface::Surface;
namespace shapes = surface::shapes;
constexpr double pi = std::numbers::pi;
constexpr int pref = 64;

double seconds_per_geometry(const sh::ShTransform& tr, const sh::ShVector& x) {
  double sink = 0.0;
  const double t = best_seconds([&] { sink += Surface(tr, x).mean_curvature()(0, 0); });
  if (std::isnan(sink)) throw Error("geometry evaluation produced NaN");
  return t;
}

// Exact mean curvature of the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 at a point on it
// (H = -1/a on a sphere of radius a, bics' sign convention).
double ellipsoid_H(const Eigen::Vector3d& ax, const Eigen::Vector3d& x) {
  const double a2 = ax[0] * ax[0], b2 = ax[1] * ax[1], c2 = ax[2] * ax[2];
  const double h = 1.0 / std::sqrt(x[0] * x[0] / (a2 * a2) + x[1] * x[1] / (b2 * b2) + x[2] * x[2] / (c2 * c2));
  return std::pow(h, 3) * (x.squaredNorm() - a2 - b2 - c2) / (2.0 * a2 * b2 * c2);
}

struct Case {
  std::string name;
  std::function<sh::ShVector(int p)> make;
  bool exact_ellipsoid;  // compare to exact formulas; otherwise to p = 64
};

}  // namespace

int accuracy_surface(const Args& args) {
  StudyOptions opt;
  if (!parse_study_options(
          args, "surface",
          "Spectral accuracy of the surface geometry versus the order p, and what it costs: area, volume, mean "
          "curvature and Gauss-Bonnet of an ellipsoid (parametrized and radial), the RBC shape and a deformed RBC, "
          "against exact values or p = 64, and the seconds of one geometry evaluation.",
          32, 6, pref, opt))
    return 0;
  const bool csv = opt.csv;
  const int pmax = opt.pmax;

  const Eigen::Vector3d ax(1.0, 0.8, 0.6);
  const double A_exact = shapes::ellipsoid_area(ax[0], ax[1], ax[2]);
  const double V_exact = 4.0 * pi / 3.0 * ax.prod();
  const std::vector<Case> cases = {
      {"ellipsoid", [&](int p) { return shapes::ellipsoid(p, ax[0], ax[1], ax[2]); }, true},
      {"ellipsoid-radial", [&](int p) { return shapes::ellipsoid_radial(p, ax[0], ax[1], ax[2]); }, true},
      {"rbc", [](int p) { return shapes::rbc_reference(p, 0.64); }, false},
      {"rbc-deformed",
       [](int p) {
         return shapes::mapped(shapes::rbc_reference(p, 0.64), [](const Eigen::Vector3d& v) {
           return Eigen::Vector3d(v.x() + 0.1 * std::sin(2 * v.y()), v.y() + 0.1 * std::sin(2 * v.z()),
                                  v.z() + 0.1 * std::sin(2 * v.x()));
         });
       },
       false},
  };

  const sh::ShTransform fine(pref);
  AccuracyTable table(csv);
  for (const Case& c : cases) {
    // reference values
    double A_ref = A_exact, V_ref = V_exact;
    sh::GridField H_ref;
    if (c.exact_ellipsoid) {
      const Surface s(fine, c.make(pref));
      H_ref = fine.grid().zeros();
      for (int i = 0; i < fine.grid().nlat(); ++i)
        for (int k = 0; k < fine.grid().nlon(); ++k) {
          // the exact point on the ellipsoid with the same parameters (theta, phi)
          const double t = fine.grid().theta(i), f = fine.grid().phi(k);
          Eigen::Vector3d u(std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), std::cos(t));
          Eigen::Vector3d x;
          if (c.name == "ellipsoid")
            x = ax.cwiseProduct(u);
          else
            x = u / std::sqrt(u.cwiseQuotient(ax).squaredNorm());
          H_ref(i, k) = ellipsoid_H(ax, x);
        }
    } else {
      const Surface s(fine, c.make(pref));
      A_ref = s.area();
      V_ref = s.volume();
      H_ref = s.mean_curvature();
    }
    for (int p = 4; p <= pmax; p += (p < 16 ? 2 : 4)) {
      if (c.name.rfind("rbc", 0) == 0 && p < 6) continue;
      const sh::ShVector x = c.make(p);
      const sh::ShTransform tr(p);
      const Surface s(tr, x);
      const double secs = seconds_per_geometry(tr, x);
      const Surface up(fine, x);  // order-p surface seen on the fine grid
      const double Herr = (up.mean_curvature() - H_ref).abs().maxCoeff();
      const double gb = s.integrate(s.gaussian_curvature());
      table.add({c.name, "area", double(p), s.area(), std::abs(s.area() - A_ref) / A_ref, secs});
      table.add({c.name, "volume", double(p), s.volume(), std::abs(s.volume() - V_ref) / V_ref, secs});
      table.add({c.name, "mean-curvature-max", double(p), Herr, Herr, secs});
      table.add({c.name, "gauss-bonnet", double(p), gb, std::abs(gb - 4.0 * pi), secs});
    }
  }
  return 0;
}

}  // namespace bics::app
