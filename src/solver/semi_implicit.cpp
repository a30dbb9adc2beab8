#include "bics/solver/semi_implicit.hpp"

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
      std::copy_n(a + i * per_cell(p) + c * 2 * sh::num_lm(p), 2 * sh::num_lm(p), reinterpret_cast<double*>(v[i][c].c.data()));
  return v;
}
void pack(const std::vector<sh::ShVector>& v, double* a, int p) {
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int c = 0; c < 3; ++c)
      std::copy_n(reinterpret_cast<const double*>(v[i][c].c.data()), 2 * sh::num_lm(p), a + i * per_cell(p) + c * 2 * sh::num_lm(p));
}
}  // namespace

SemiImplicitEuler::SemiImplicitEuler(CellModel& model, VelocitySolver& linear, double gmres_rtol)
    : model_(model), linear_(linear), rtol_(gmres_rtol) {
  for (std::size_t i = 0; i < model.size(); ++i)
    require(!model.cell(i).body.rigid && model.cell(i).body.lambda == 1.0,
            "the semi-implicit scheme handles deformable cells with viscosity ratio 1; use an explicit integrator");
}

void SemiImplicitEuler::step(double dt, std::vector<sh::ShVector>& x) {
  log::Scope scope(log::event("SemiImplicitStep"));
  const int p = model_.order();
  const std::size_t n = x.size();
  const std::vector<sh::ShVector> u0 = model_.velocity(x);  // u(x_n) with the imposed flow
  const std::vector<sh::ShVector> f0 = model_.loads(x);
  const std::vector<Body> bodies(n, Body::fluid());
  const sh::ShTransform tp(p);
  double xn = 0;
  for (const auto& cell : x)
    for (const auto& c : cell) xn += c.c.squaredNorm();
  // (I - dt S_n J_n) v, with J_n v by a forward difference scaled to the size of v
  auto apply = [&](const double* in, double* out) {
    const std::vector<sh::ShVector> v = unpack(in, n, p);
    double vn = 0;
    for (const auto& cell : v)
      for (const auto& c : cell) vn += c.c.squaredNorm();
    std::vector<sh::ShVector> r = v;
    if (vn > 0) {
      const double eps = 1e-7 * (1.0 + std::sqrt(xn)) / std::sqrt(vn);
      std::vector<sh::ShVector> xe = x;
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) xe[i][c].c += eps * v[i][c].c;
      std::vector<sh::ShVector> Jv = model_.loads(xe);
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) Jv[i][c].c = (Jv[i][c].c - f0[i][c].c) / eps;
      const std::vector<kernels::Points> u = linear_.solve(x, Jv, bodies);
      for (std::size_t i = 0; i < n; ++i) {
        const sh::ShVector uc = tp.analyze(quadrature::to_grid(u[i], tp.grid().nlat(), tp.grid().nlon()));
        for (int c = 0; c < 3; ++c) r[i][c].c -= dt * uc[c].c;
      }
    }
    pack(r, out, p);
  };
  std::vector<double> b(n * per_cell(p)), d;
  std::vector<sh::ShVector> rhs = u0;
  for (auto& cell : rhs)
    for (auto& c : cell) c.c *= dt;
  pack(rhs, b.data(), p);
  d = b;  // initial guess: the explicit Euler step
  // the operator couples the cells of all ranks: distributed on the solver's communicator
  const KrylovResult res = gmres_solve(linear_.comm(), "bics_si_", PetscInt(b.size()), apply, b, d, rtol_, 200);
  iterations_ = res.iterations;
  if (!res.converged) throw Error("GMRES did not converge in the semi-implicit step (" + res.reason + "); reduce dt");
  const std::vector<sh::ShVector> delta = unpack(d.data(), n, p);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) x[i][c].c += delta[i][c].c;
}

}  // namespace bics::solver
