#include "bics/solver/model.hpp"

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
    if (cells_[i].membrane) f[i] = cells_[i].membrane->load(x[i]);
    else f[i] = {sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
  }
  return f;
}

std::vector<sh::ShVector> CellModel::velocity(const std::vector<sh::ShVector>& x) {
  std::vector<double> lambda(cells_.size());
  for (std::size_t i = 0; i < cells_.size(); ++i) lambda[i] = cells_[i].lambda;
  const std::vector<Points> u = solver_.solve(x, loads(x), lambda);
  std::vector<sh::ShVector> uc(u.size());
  for (std::size_t i = 0; i < u.size(); ++i)
    uc[i] = tp_.analyze(quadrature::to_grid(u[i], tp_.grid().nlat(), tp_.grid().nlon()));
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

}  // namespace bics::solver
