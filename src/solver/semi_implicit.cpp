#include "bics/solver/semi_implicit.hpp"

#include <cmath>

#include "bics/solver/krylov.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"

namespace bics::solver {

namespace {
int per_cell(int p) { return 3 * 2 * sh::num_lm(p); }

std::vector<sh::ShVector> unpack(const double* a, std::size_t n, int p) {
  std::vector<sh::ShVector> v(n, {sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)});
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c)
      std::copy_n(a + i * per_cell(p) + c * 2 * sh::num_lm(p), 2 * sh::num_lm(p),
                  reinterpret_cast<double*>(v[i][c].c.data()));
  return v;
}
// y += a x, cell by cell
void axpy(double a, const std::vector<sh::ShVector>& x, std::vector<sh::ShVector>& y) {
  for (std::size_t i = 0; i < y.size(); ++i)
    for (int k = 0; k < 3; ++k) y[i][k].c += a * x[i][k].c;
}
// sum of the squared coefficients of all cells (the FD step's scale)
double squared_norm(const std::vector<sh::ShVector>& v) {
  double s = 0;
  for (const auto& cell : v)
    for (const auto& cc : cell) s += cc.c.squaredNorm();
  return s;
}
void pack(const std::vector<sh::ShVector>& v, double* a, int p) {
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int c = 0; c < 3; ++c)
      std::copy_n(reinterpret_cast<const double*>(v[i][c].c.data()), 2 * sh::num_lm(p),
                  a + i * per_cell(p) + c * 2 * sh::num_lm(p));
}
}  // namespace

SemiImplicit::SemiImplicit(CellModel& model, VelocitySolver& linear, SemiImplicitOptions o)
    : model_(model), linear_(linear), o_(o) {
  for (std::size_t i = 0; i < model.size(); ++i)
    require(!model.cell(i).body.rigid && model.cell(i).body.lambda == 1.0,
            "the semi-implicit scheme handles deformable cells with viscosity ratio 1; use an explicit integrator");
  require(o_.order == 1 || o_.order == 2, "the semi-implicit scheme has order 1 (Euler) or 2 (ROS2)");
  require(o_.precondition_every >= 0, "precondition_every must be 0 (no preconditioner) or a number of steps");
  if (o_.precondition_every > 0)
    self_ = std::make_unique<VelocitySolver>(free_space_, ShearFlow{0.0}, linear.discretization(), PETSC_COMM_SELF);
}

SemiImplicit::~SemiImplicit() = default;

void SemiImplicit::build_preconditioner(double c, const std::vector<sh::ShVector>& x,
                                        const std::vector<sh::ShVector>& f0) {
  log::Scope scope(log::event("SemiImplicitPC"));
  const int p = model_.order();
  const std::size_t n = x.size();
  const int m = per_cell(p);
  const sh::ShTransform tp(p);
  std::vector<double> xa(n * m);
  pack(x, xa.data(), p);
  // the cells' own single layers, as matrices from load to velocity coefficients (geometry only):
  // rebuilt every precondition_every steps
  if (single_layers_.empty() || since_build_ >= o_.precondition_every) {
    log::Scope s_scope(log::event("SemiImplicitPCS"));
    single_layers_.assign(n, Eigen::MatrixXd::Zero(m, m));
    const std::vector<Body> one(1, Body::fluid());
    std::vector<double> e(m, 0.0);
    for (int j = 0; j < m; ++j) {
      e[j] = 1.0;
      const std::vector<sh::ShVector> load = unpack(e.data(), 1, p);
      e[j] = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const std::vector<kernels::Points> u = self_->solve({x[i]}, load, one);
        std::vector<double> col(m);
        pack({tp.analyze(quadrature::to_grid(u[0], tp.grid().nlat(), tp.grid().nlon()))}, col.data(), p);
        single_layers_[i].col(j) = Eigen::Map<const Eigen::VectorXd>(col.data(), m);
      }
    }
    since_build_ = 0;
  }
  // the loads' Jacobians (cheap: one load per column, all cells at once), every step
  std::vector<double> eps(n);
  for (std::size_t i = 0; i < n; ++i) {
    double sq = 0;
    for (int k = 0; k < m; ++k) sq += xa[i * m + k] * xa[i * m + k];
    eps[i] = 1e-7 * (1.0 + std::sqrt(sq));
  }
  std::vector<Eigen::MatrixXd> J(n, Eigen::MatrixXd(m, m));
  std::vector<double> fa(n * m), fea(n * m);
  pack(f0, fa.data(), p);
  for (int j = 0; j < m; ++j) {
    std::vector<double> xe = xa;
    for (std::size_t i = 0; i < n; ++i) xe[i * m + j] += eps[i];
    pack(model_.loads(unpack(xe.data(), n, p)), fea.data(), p);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < m; ++k) J[i](k, j) = (fea[i * m + k] - fa[i * m + k]) / eps[i];
  }
  blocks_.clear();
  for (std::size_t i = 0; i < n; ++i)
    blocks_.emplace_back(Eigen::MatrixXd(Eigen::MatrixXd::Identity(m, m) - c * single_layers_[i] * J[i]));
}

void SemiImplicit::step(double dt, std::vector<sh::ShVector>& x) {
  log::Scope scope(log::event("SemiImplicitStep"));
  const int p = model_.order();
  const std::size_t n = x.size();
  const int m = per_cell(p);
  // Euler: (I - dt W) k = u(x_n), x_{n+1} = x_n + dt k. ROS2 (gamma = 1 + 1/sqrt 2):
  // (I - gamma dt W) k1 = u(x_n), (I - gamma dt W) k2 = u(x_n + dt k1) - 2 k1,
  // x_{n+1} = x_n + dt (3 k1 + k2)/2, with W = S_n J_n frozen at x_n for both stages.
  const double c = o_.order == 2 ? (1.0 + 1.0 / std::sqrt(2.0)) * dt : dt;
  const std::vector<sh::ShVector> u0 = model_.velocity(x);  // u(x_n) with the imposed flow
  const std::vector<sh::ShVector> f0 = model_.loads(x);
  const std::vector<Body> bodies(n, Body::fluid());
  const sh::ShTransform tp(p);
  const double xn = squared_norm(x);
  // (I - c S_n J_n) v, with J_n v by a forward difference scaled to the size of v
  auto apply = [&](const double* in, double* out) {
    const std::vector<sh::ShVector> v = unpack(in, n, p);
    const double vn = squared_norm(v);
    std::vector<sh::ShVector> r = v;
    if (vn > 0) {
      const double eps = 1e-7 * (1.0 + std::sqrt(xn)) / std::sqrt(vn);
      std::vector<sh::ShVector> xe = x;
      axpy(eps, v, xe);
      std::vector<sh::ShVector> Jv = model_.loads(xe);
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) Jv[i][k].c = (Jv[i][k].c - f0[i][k].c) / eps;
      const std::vector<kernels::Points> u = linear_.solve(x, Jv, bodies);
      for (std::size_t i = 0; i < n; ++i) {
        const sh::ShVector uc = tp.analyze(quadrature::to_grid(u[i], tp.grid().nlat(), tp.grid().nlon()));
        for (int k = 0; k < 3; ++k) r[i][k].c -= c * uc[k].c;
      }
    }
    pack(r, out, p);
  };
  if (o_.precondition_every > 0) build_preconditioner(c, x, f0);
  ++since_build_;
  const LinearMap precondition = [&](const double* in, double* out) {
    for (std::size_t i = 0; i < blocks_.size(); ++i)
      Eigen::Map<Eigen::VectorXd>(out + i * m, m) = blocks_[i].solve(Eigen::Map<const Eigen::VectorXd>(in + i * m, m));
  };
  iterations_ = 0;
  // k = (I - c W)^-1 r, starting from k = r (the explicit step); the operator couples the cells of
  // all ranks: distributed on the solver's communicator
  auto solve = [&](const std::vector<sh::ShVector>& r) {
    std::vector<double> b(n * m);
    pack(r, b.data(), p);
    std::vector<double> k = b;
    const bool pre = o_.precondition_every > 0;
    if (!gmres_ || gmres_->local_size() != PetscInt(b.size()))
      gmres_ = std::make_unique<GmresSolver>(linear_.comm(), "bics_si_", PetscInt(b.size()), pre, o_.gmres_rtol,
                                             o_.max_iterations);
    const KrylovResult res = gmres_->solve(apply, b, k, pre ? &precondition : nullptr);
    iterations_ += res.iterations;
    if (!res.converged) throw Error("GMRES did not converge in the semi-implicit step (" + res.reason + "); reduce dt");
    return unpack(k.data(), n, p);
  };
  const std::vector<sh::ShVector> k1 = solve(u0);
  if (o_.order == 1) {
    axpy(dt, k1, x);
    return;
  }
  std::vector<sh::ShVector> x1 = x;
  axpy(dt, k1, x1);
  std::vector<sh::ShVector> r2 = model_.velocity(x1);
  axpy(-2.0, k1, r2);
  const std::vector<sh::ShVector> k2 = solve(r2);
  axpy(1.5 * dt, k1, x);
  axpy(0.5 * dt, k2, x);
}

}  // namespace bics::solver
