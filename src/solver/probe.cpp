#include "bics/solver/probe.hpp"

#include <numbers>

#include "bics/quadrature/sources.hpp"
#include "bics/surface/shapes.hpp"
#include "bics/surface/surface.hpp"
#include "bics/util/error.hpp"

namespace bics::solver {

std::vector<ProbeValue> probe(VelocitySolver& solver, const std::vector<sh::ShVector>& x,
                              const std::vector<sh::ShVector>& f, const std::vector<Body>& bodies,
                              const std::vector<Eigen::Vector3d>& centers, double r) {
  int size = 1;
  MPI_Comm_size(solver.comm(), &size);
  require(size == 1, "probe: the flow at points is evaluated on one rank");
  require(r > 0, "probe: the probe radius must be positive");
  require(x.size() == f.size() && x.size() == bodies.size(), "probe: one load and one body per shape");
  const int p = solver.discretization().p;
  const sh::ShGrid grid(p);
  // the cells, then per centre a sphere of radius r and one of r/2, without load, of the fluid's viscosity
  std::vector<sh::ShVector> xs = x, fs = f;
  std::vector<Body> bs = bodies;
  for (const Eigen::Vector3d& c : centers)
    for (double rk : {r, 0.5 * r}) {
      xs.push_back(surface::shapes::sphere(p, rk, c));
      fs.push_back({sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)});
      bs.push_back(Body::fluid(1.0));
    }
  const std::vector<Points> u = solver.solve(xs, fs, bs);
  const Eigen::Map<const Eigen::VectorXd> w(grid.weights().data(), grid.weights().size());
  auto mean = [&](std::size_t k) -> Eigen::Vector3d {
    // grid fields are stored column-major like the solver's rows of points (quadrature::to_points)
    return (u[k].transpose() * w) / (4.0 * std::numbers::pi);
  };
  std::vector<ProbeValue> out;
  for (std::size_t n = 0; n < centers.size(); ++n) {
    const Eigen::Vector3d m1 = mean(x.size() + 2 * n), m2 = mean(x.size() + 2 * n + 1);
    // m(s) = u + s^2/6 lap u at s = r and r/2
    out.push_back({centers[n], (4.0 * m2 - m1) / 3.0, m1, 8.0 * (m1 - m2) / (r * r)});
  }
  return out;
}

std::vector<CellMotion> cell_velocities(VelocitySolver& solver, const std::vector<sh::ShVector>& x,
                                        const std::vector<sh::ShVector>& f, const std::vector<Body>& bodies) {
  int size = 1;
  MPI_Comm_size(solver.comm(), &size);
  require(size == 1, "cell_velocities: the cells' velocities are evaluated on one rank");
  require(x.size() == f.size() && x.size() == bodies.size(), "cell_velocities: one load and one body per shape");
  // the flow on the order-p grid, analysed, and the integral on a grid of twice the order (the
  // integrand is of about three times the surface's degree)
  const int p = solver.discretization().p;
  const sh::ShTransform tp(p), tq(2 * p);
  const std::vector<Points> u = solver.solve(x, f, bodies);
  std::vector<CellMotion> out;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const surface::Surface s(tq, x[i]);
    const sh::GridVector ug = tq.synthesize(tp.analyze(quadrature::to_grid(u[i], tp.grid().nlat(), tp.grid().nlon())));
    const Eigen::Vector3d c = s.centroid();
    const sh::GridVector& n = s.normal();
    const sh::GridField un = ug[0] * n[0] + ug[1] * n[1] + ug[2] * n[2];
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = s.integrate((s.position()[k] - c[k]) * un);
    out.push_back({c, v / s.volume()});
  }
  return out;
}

}  // namespace bics::solver
