#include "bics/solver/model.hpp"

#include <algorithm>
#include <cmath>

#include "bics/surface/surface.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"

namespace bics::solver {

CellModel::CellModel(VelocitySolver& solver, std::vector<CellSpec> cells)
    : solver_(solver), cells_(std::move(cells)), tp_(solver.discretization().p) {}

std::vector<sh::ShVector> CellModel::loads(const std::vector<sh::ShVector>& x) const {
  require(x.size() == cells_.size(), "cell model: one shape per cell");
  log::Scope scope(log::event("MembraneLoad"));
  std::vector<sh::ShVector> f(x.size());
  const int p = solver_.discretization().p;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (cells_[i].membrane && !cells_[i].body.rigid)
      f[i] = cells_[i].membrane->load(x[i]);
    else
      f[i] = {sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
  }
  return f;
}

std::vector<sh::ShVector> CellModel::velocity(const std::vector<sh::ShVector>& x) {
  std::vector<Body> bodies(cells_.size());
  for (std::size_t i = 0; i < cells_.size(); ++i) bodies[i] = cells_[i].body;
  std::vector<Points> u = solver_.solve(x, loads(x), bodies);
  std::vector<sh::ShVector> uc(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (cells_[i].normal_motion) {
      const Points n = quadrature::to_points(surface::Surface(tp_, x[i]).normal());
      const Eigen::VectorXd un = (u[i].cwiseProduct(n)).rowwise().sum();
      u[i] = n.array().colwise() * un.array();
    }
    uc[i] = tp_.analyze(quadrature::to_grid(u[i], tp_.grid().nlat(), tp_.grid().nlon()));
  }
  return uc;
}

namespace {
std::vector<sh::ShVector> axpy(const std::vector<sh::ShVector>& x, double a, const std::vector<sh::ShVector>& k) {
  std::vector<sh::ShVector> y = x;
  for (std::size_t i = 0; i < y.size(); ++i)
    for (int c = 0; c < 3; ++c) y[i][c].c += a * k[i][c].c;
  return y;
}
}  // namespace

void rk_step(RkScheme scheme, const Rhs& rhs, double t, double dt, std::vector<sh::ShVector>& x) {
  if (scheme == RkScheme::Heun2) {
    const auto k1 = rhs(t, x);
    const auto k2 = rhs(t + dt, axpy(x, dt, k1));
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int c = 0; c < 3; ++c) x[i][c].c += 0.5 * dt * (k1[i][c].c + k2[i][c].c);
    return;
  }
  const auto k1 = rhs(t, x);
  const auto k2 = rhs(t + 0.5 * dt, axpy(x, 0.5 * dt, k1));
  const auto k3 = rhs(t + 0.5 * dt, axpy(x, 0.5 * dt, k2));
  const auto k4 = rhs(t + dt, axpy(x, dt, k3));
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int c = 0; c < 3; ++c) x[i][c].c += dt / 6.0 * (k1[i][c].c + 2.0 * k2[i][c].c + 2.0 * k3[i][c].c + k4[i][c].c);
}

AdaptiveRk23::AdaptiveRk23(AdaptiveOptions o) : o_(o) {
  require(o.rtol > 0 && o.atol > 0, "adaptive time stepping: rtol and atol must be positive");
  require(o.dt_min > 0 && o.dt_max >= o.dt_min, "adaptive time stepping: need 0 < dt_min <= dt_max");
}

StepReport AdaptiveRk23::step(const Rhs& rhs, double t, double dt, std::vector<sh::ShVector>& x) {
  // Bogacki-Shampine tableau
  const auto k1 = rhs(t, x);
  const auto k2 = rhs(t + 0.5 * dt, axpy(x, 0.5 * dt, k1));
  const auto k3 = rhs(t + 0.75 * dt, axpy(x, 0.75 * dt, k2));
  std::vector<sh::ShVector> x3 = x;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int c = 0; c < 3; ++c)
      x3[i][c].c += dt * (2.0 / 9.0 * k1[i][c].c + 1.0 / 3.0 * k2[i][c].c + 4.0 / 9.0 * k3[i][c].c);
  const auto k4 = rhs(t + dt, x3);
  double err = 0.0;
  bool finite = true;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const Eigen::VectorXcd e =
          dt * (-5.0 / 72.0 * k1[i][c].c + 1.0 / 12.0 * k2[i][c].c + 1.0 / 9.0 * k3[i][c].c - 1.0 / 8.0 * k4[i][c].c);
      for (Eigen::Index j = 0; j < e.size(); ++j) {
        const double scale = o_.atol + o_.rtol * std::abs(x3[i][c].c[j]);
        const double r = std::abs(e[j]) / scale;
        finite = finite && std::isfinite(r) && std::isfinite(std::abs(x3[i][c].c[j]));
        err = std::max(err, r);
      }
    }
  StepReport rep;
  rep.dt_used = dt;
  rep.error = finite ? err : INFINITY;
  const double factor = finite ? std::clamp(0.9 * std::pow(std::max(err, 1e-10), -1.0 / 3.0), 0.2, 2.0) : 0.2;
  rep.dt_next = std::clamp(dt * factor, o_.dt_min, o_.dt_max);
  rep.accepted = finite && err <= 1.0;
  if (rep.accepted) {
    x = std::move(x3);
    ++accepted_;
  } else {
    ++rejected_;
  }
  return rep;
}

double AdaptiveRk23::advance(const Rhs& rhs, double t0, double t1, double dt, std::vector<sh::ShVector>& x) {
  double t = t0;
  while (t < t1 - 1e-14 * std::max(1.0, std::abs(t1))) {
    const double h = std::min(dt, t1 - t);
    const StepReport r = step(rhs, t, h, x);
    if (r.accepted)
      t += h;
    else if (h <= o_.dt_min * (1 + 1e-12))
      throw Error("adaptive time stepping: the step fell to dt_min = " + std::to_string(o_.dt_min) +
                  " at t = " + std::to_string(t) + " (error estimate " + std::to_string(r.error) +
                  "); the run is unstable or too stiff for explicit steps: lower Ca stiffness, raise p, or use the "
                  "semi-implicit scheme");
    dt = r.dt_next;
  }
  return dt;
}

}  // namespace bics::solver
