#include "bics/solver/velocity.hpp"

#include <cmath>
#include <numbers>

#include "bics/util/error.hpp"
#include "bics/util/log.hpp"

namespace bics::solver {

namespace {
constexpr double inv8pi = 1.0 / (8.0 * std::numbers::pi);

// Concatenate a per-rank block of rows over all ranks (same order on every rank).
Points allgather_rows(const Points& local, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (size == 1) return local;
  int n = int(local.size());
  std::vector<int> counts(size), displs(size, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < size; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  Points all((displs.back() + counts.back()) / 3, 3);
  MPI_Allgatherv(local.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, comm);
  return all;
}
// Calls body(cell, first, count) for each run of consecutive sources owned by one cell.
template <class Body>
void for_each_source_block(const std::vector<int>& owner, Body&& body) {
  std::size_t s0 = 0;
  while (s0 < owner.size()) {
    std::size_t s1 = s0;
    while (s1 < owner.size() && owner[s1] == owner[s0]) ++s1;
    body(owner[s0], Eigen::seqN(Eigen::Index(s0), Eigen::Index(s1 - s0)));
    s0 = s1;
  }
}
}  // namespace

// Per-solve data of this rank's cells.
struct VelocitySolver::Cells {
  std::vector<surface::Surface> on_p, on_q;   // each cell on the order-p and upsampled grids
  std::vector<quadrature::SurfaceSources> src;
  std::vector<Body> body;
  std::vector<double> c;         // double-layer coefficient: 1 - lambda (fluid), 1 (rigid)
  // rigid projections: area, area centroid and the matrix M = int (|r|^2 I - r r^T) dA (order-p grid)
  std::vector<double> area;
  std::vector<Eigen::Vector3d> centroid;
  std::vector<Eigen::Matrix3d> Minv;
  // global far-field source list (all ranks' cells, upsampled), with owner cell ids
  Points y_all, n_all;
  Eigen::VectorXd w_all;
  std::vector<int> owner_all;  // global cell index of each source
  int first_global = 0;        // global index of this rank's first cell
  std::vector<double> c_all;  // double-layer coefficient of every global cell
  int npts_p = 0;
};

VelocitySolver::VelocitySolver(const kernels::Kernel& kernel, ShearFlow flow, Discretization d, MPI_Comm comm)
    : kernel_(kernel), flow_(flow), d_(d), comm_(comm), tp_(d.p), tq_(d.q_smooth), singular_(d.p, d.q_singular) {
  require(d.q_smooth >= d.p, "velocity solver: the upsampled order must be at least p");
}

VelocitySolver::~VelocitySolver() = default;

void VelocitySolver::apply_double_layer(const Cells& cells, const std::vector<Points>& u, std::vector<Points>& out) const {
  // out_i = sum_j c_j DL_j[u_j](x_i), c_j = 1 - lambda_j (fluid) or 1 (rigid, density psi_j)
  const std::size_t nc = cells.on_p.size();
  Points m_local(0, 3);
  std::vector<sh::ShVector> uc(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    uc[i] = tp_.analyze(quadrature::to_grid(u[i], tp_.grid().nlat(), tp_.grid().nlon()));
    const Points uq = quadrature::to_points(tq_.synthesize(sh::resample(uc[i], d_.q_smooth)));
    Points m = quadrature::weighted(uq, cells.src[i].w) * cells.c[i];
    Points grown(m_local.rows() + m.rows(), 3);
    grown << m_local, m;
    m_local = std::move(grown);
  }
  const Points m_all = allgather_rows(m_local, comm_);
  for (std::size_t i = 0; i < nc; ++i) {
    const int gi = cells.first_global + int(i);
    if (cells.c[i] != 0.0) {
      log::Scope scope(log::event("QuadSingular"));
      out[i] += cells.c[i] * singular_.double_layer(cells.on_p[i], uc[i]);
    }
    // other cells (and the regular remainder of the own one): smooth rule
    log::Scope scope(log::event("FarField"));
    Points acc = Points::Zero(out[i].rows(), 3);
    const Points xt = quadrature::to_points(cells.on_p[i].position());
    for_each_source_block(cells.owner_all, [&](int gj, auto rows) {
      if (cells.c_all[gj] == 0.0) return;
      // other bodies: the whole kernel; the own body: only its regular remainder (the singular
      // free-space part is the rotated quadrature above)
      if (gj != gi) kernel_.stresslet(xt, cells.y_all(rows, Eigen::all), cells.n_all(rows, Eigen::all), m_all(rows, Eigen::all), acc);
      else if (kernel_.has_regular_part())
        kernel_.regular_stresslet(xt, cells.y_all(rows, Eigen::all), cells.n_all(rows, Eigen::all), m_all(rows, Eigen::all), acc);
    });
    out[i] += acc * inv8pi;
  }
}

PetscErrorCode VelocitySolver::mult(Mat A, Vec xv, Vec yv) {
  PetscFunctionBeginUser;
  VelocitySolver* self = nullptr;
  PetscCall(MatShellGetContext(A, &self));
  const Cells& cells = *self->active_;
  const std::size_t nc = cells.on_p.size();
  const PetscScalar* xa = nullptr;
  PetscScalar* ya = nullptr;
  PetscCall(VecGetArrayRead(xv, &xa));
  std::vector<Points> u(nc), out(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    u[i] = Eigen::Map<const Points>(xa + i * 3 * cells.npts_p, cells.npts_p, 3);
    // fluid: (1 + lambda)/2 u; rigid: (1/2 + P) psi
    out[i] = cells.body[i].rigid ? Points(0.5 * u[i] + self->rigid_projection(cells, i, u[i]))
                                 : Points(0.5 * (1.0 + cells.body[i].lambda) * u[i]);
  }
  PetscCall(VecRestoreArrayRead(xv, &xa));
  std::vector<Points> dl(nc);
  for (std::size_t i = 0; i < nc; ++i) dl[i] = Points::Zero(cells.npts_p, 3);
  self->apply_double_layer(cells, u, dl);
  PetscCall(VecGetArray(yv, &ya));
  // fluid rows: A u - sum c DL; rigid rows: (1/2 + P) psi + sum c DL (their right-hand side is -b)
  for (std::size_t i = 0; i < nc; ++i)
    Eigen::Map<Points>(ya + i * 3 * cells.npts_p, cells.npts_p, 3) = cells.body[i].rigid ? Points(out[i] + dl[i]) : Points(out[i] - dl[i]);
  PetscCall(VecRestoreArray(yv, &ya));
  PetscFunctionReturn(0);
}

std::vector<Points> VelocitySolver::solve(const std::vector<sh::ShVector>& x, const std::vector<sh::ShVector>& f,
                                          const std::vector<double>& lambda) {
  std::vector<Body> bodies;
  for (double l : lambda) bodies.push_back(Body::fluid(l));
  return solve(x, f, bodies);
}

Points VelocitySolver::rigid_projection(const Cells& cells, std::size_t i, const Points& psi) const {
  // P[psi] = U + Omega x r, U = (1/A) int psi dA, Omega = M^-1 int r x psi dA, r = x - centroid
  const surface::Surface& s = cells.on_p[i];
  const sh::GridField w = s.grid().weights() * s.area_element();
  const Points xs = quadrature::to_points(s.position());
  Eigen::Vector3d U = Eigen::Vector3d::Zero(), T = Eigen::Vector3d::Zero();
  for (Eigen::Index j = 0; j < psi.rows(); ++j) {
    const Eigen::Vector3d r = xs.row(j).transpose() - cells.centroid[i], v = psi.row(j).transpose();
    U += w(j) * v;
    T += w(j) * r.cross(v);
  }
  U /= cells.area[i];
  const Eigen::Vector3d Om = cells.Minv[i] * T;
  Points out(psi.rows(), 3);
  for (Eigen::Index j = 0; j < psi.rows(); ++j)
    out.row(j) = (U + Om.cross(xs.row(j).transpose() - cells.centroid[i])).transpose();
  return out;
}

std::vector<Points> VelocitySolver::solve(const std::vector<sh::ShVector>& x, const std::vector<sh::ShVector>& f,
                                          const std::vector<Body>& bodies) {
  require(x.size() == f.size() && x.size() == bodies.size(), "velocity solver: one shape, load and body per cell");
  const std::size_t nc = x.size();
  Cells cells;
  cells.npts_p = tp_.grid().size();
  cells.body = bodies;
  {
    log::Scope scope(log::event("CellGeometry"));
    for (std::size_t i = 0; i < nc; ++i) {
      require(x[i][0].p == d_.p && f[i][0].p == d_.p, "velocity solver: shapes and loads must be of order p");
      cells.on_p.emplace_back(tp_, x[i]);
      cells.on_q.emplace_back(tq_, x[i]);
      cells.src.push_back(quadrature::surface_sources(cells.on_q.back()));
      cells.c.push_back(bodies[i].rigid ? 1.0 : 1.0 - bodies[i].lambda);
      const surface::Surface& s = cells.on_p.back();
      const double A = s.area();
      Eigen::Vector3d c;
      for (int k = 0; k < 3; ++k) c[k] = s.integrate(s.position()[k]) / A;
      Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
      if (bodies[i].rigid) {
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            M(a, b) = -s.integrate((s.position()[a] - c[a]) * (s.position()[b] - c[b]));
        const double tr = -M.trace();
        M += tr * Eigen::Matrix3d::Identity();
      }
      cells.area.push_back(A);
      cells.centroid.push_back(c);
      cells.Minv.push_back(bodies[i].rigid ? Eigen::Matrix3d(M.inverse()) : Eigen::Matrix3d::Zero());
    }
  }
  // global indexing of cells and gathered far-field sources
  int nlocal = int(nc), first = 0, ncells = 0;
  MPI_Exscan(&nlocal, &first, 1, MPI_INT, MPI_SUM, comm_);
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) first = 0;
  MPI_Allreduce(&nlocal, &ncells, 1, MPI_INT, MPI_SUM, comm_);
  cells.first_global = first;
  Points y_local(0, 3), n_local(0, 3), q_local(0, 3), own_local(0, 3);
  Points completion_local(0, 3);  // per rigid body: centroid, force, torque (three rows)
  {
    std::vector<Points> ys, ns, qs, os, cs;
    for (std::size_t i = 0; i < nc; ++i) {
      Points fq = quadrature::to_points(tq_.synthesize(sh::resample(f[i], d_.q_smooth)));
      if (bodies[i].rigid) fq.setZero();  // a rigid body carries no membrane load
      ys.push_back(cells.src[i].x);
      ns.push_back(cells.src[i].n);
      qs.push_back(quadrature::weighted(fq, cells.src[i].w));
      Points o(cells.src[i].x.rows(), 3);
      o.col(0).setConstant(first + int(i));
      o.col(1).setConstant(cells.c[i]);
      o.col(2) = cells.src[i].w;
      os.push_back(o);
      if (bodies[i].rigid && (bodies[i].force.norm() > 0 || bodies[i].torque.norm() > 0)) {
        Points c(3, 3);
        c.row(0) = cells.centroid[i].transpose();
        c.row(1) = bodies[i].force.transpose();
        c.row(2) = bodies[i].torque.transpose();
        cs.push_back(c);
      }
    }
    auto stack = [](const std::vector<Points>& parts) {
      Eigen::Index n = 0;
      for (const auto& p : parts) n += p.rows();
      Points all(n, 3);
      Eigen::Index r = 0;
      for (const auto& p : parts) {
        all.middleRows(r, p.rows()) = p;
        r += p.rows();
      }
      return all;
    };
    y_local = stack(ys);
    n_local = stack(ns);
    q_local = stack(qs);
    own_local = stack(os);
    completion_local = stack(cs);
  }
  cells.y_all = allgather_rows(y_local, comm_);
  cells.n_all = allgather_rows(n_local, comm_);
  const Points q_all = allgather_rows(q_local, comm_);
  const Points own_all = allgather_rows(own_local, comm_);
  const Points completion_all = allgather_rows(completion_local, comm_);
  cells.owner_all.resize(own_all.rows());
  cells.w_all = own_all.col(2);
  cells.c_all.assign(ncells, 0.0);
  for (Eigen::Index s = 0; s < own_all.rows(); ++s) {
    cells.owner_all[s] = int(own_all(s, 0));
    cells.c_all[cells.owner_all[s]] = own_all(s, 1);
  }
  for (Eigen::Index r = 0; r < completion_all.rows(); r += 3)
    require(completion_all.row(r + 2).norm() == 0.0 || !kernel_.has_regular_part(),
            "a prescribed torque needs the rotlet of the domain; only free space provides it (set the torque to zero)");

  // right-hand side: u_inf + single layers + completion flows of rigid bodies with prescribed F, L
  std::vector<Points> rhs(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    const int gi = first + int(i);
    const Points xt = quadrature::to_points(cells.on_p[i].position());
    Points u(xt.rows(), 3);
    for (Eigen::Index t = 0; t < xt.rows(); ++t) u.row(t) = flow_(xt.row(t).transpose()).transpose();
    if (!bodies[i].rigid) {
      log::Scope scope(log::event("QuadSingular"));
      u += singular_.single_layer(cells.on_p[i], f[i]);
    }
    log::Scope scope(log::event("FarField"));
    Points acc = Points::Zero(xt.rows(), 3);
    for_each_source_block(cells.owner_all, [&](int gj, auto rows) {
      if (gj != gi) kernel_.stokeslet(xt, cells.y_all(rows, Eigen::all), q_all(rows, Eigen::all), acc);
      else if (kernel_.has_regular_part()) kernel_.regular_stokeslet(xt, cells.y_all(rows, Eigen::all), q_all(rows, Eigen::all), acc);
    });
    for (Eigen::Index r = 0; r < completion_all.rows(); r += 3) {
      const Points xc = completion_all.row(r), F = completion_all.row(r + 1);
      kernel_.stokeslet(xt, xc, F, acc);
      const Eigen::Vector3d L = completion_all.row(r + 2).transpose();
      if (L.norm() > 0)
        for (Eigen::Index t = 0; t < xt.rows(); ++t) {
          const Eigen::Vector3d d = xt.row(t).transpose() - xc.row(0).transpose();
          acc.row(t) += L.cross(d).transpose() / std::pow(d.norm(), 3);  // rotlet (free space)
        }
    }
    rhs[i] = u + acc * inv8pi;
  }

  bool any_contrast = false;
  for (double c : cells.c_all) any_contrast = any_contrast || (c != 0.0);
  iterations_ = 0;
  if (!any_contrast) return rhs;  // explicit: no linear solve

  // second-kind system with GMRES on a MatShell
  log::Scope scope(log::event("GMRES"));
  const PetscInt nloc = PetscInt(nc) * 3 * cells.npts_p;
  Mat A;
  Vec b, sol;
  KSP ksp;
  auto check = [](PetscErrorCode ierr) {
    if (ierr) throw Error("PETSc failed in the velocity solve (error code " + std::to_string(ierr) + ")");
  };
  check(MatCreateShell(comm_, nloc, nloc, PETSC_DETERMINE, PETSC_DETERMINE, this, &A));
  check(MatShellSetOperation(A, MATOP_MULT, (void (*)(void))mult));
  check(MatCreateVecs(A, &sol, &b));
  PetscScalar* ba = nullptr;
  check(VecGetArray(b, &ba));
  for (std::size_t i = 0; i < nc; ++i)  // rigid rows carry -b (see mult)
    Eigen::Map<Points>(ba + i * 3 * cells.npts_p, cells.npts_p, 3) = bodies[i].rigid ? Points(-rhs[i]) : rhs[i];
  check(VecRestoreArray(b, &ba));
  check(VecCopy(b, sol));  // initial guess: the lambda = 1 velocity
  check(KSPCreate(comm_, &ksp));
  check(KSPSetOptionsPrefix(ksp, "bics_"));
  check(KSPSetType(ksp, KSPGMRES));
  check(KSPSetOperators(ksp, A, A));
  PC pc;
  check(KSPGetPC(ksp, &pc));
  check(PCSetType(pc, PCNONE));
  check(KSPSetTolerances(ksp, d_.gmres_rtol, PETSC_DEFAULT, PETSC_DEFAULT, d_.gmres_max_it));
  check(KSPSetInitialGuessNonzero(ksp, PETSC_TRUE));
  check(KSPSetFromOptions(ksp));
  active_ = &cells;
  check(KSPSolve(ksp, b, sol));
  active_ = nullptr;
  KSPConvergedReason reason;
  PetscInt its = 0;
  check(KSPGetConvergedReason(ksp, &reason));
  check(KSPGetIterationNumber(ksp, &its));
  iterations_ = int(its);
  std::vector<Points> u(nc);
  const PetscScalar* sa = nullptr;
  check(VecGetArrayRead(sol, &sa));
  for (std::size_t i = 0; i < nc; ++i) {
    u[i] = Eigen::Map<const Points>(sa + i * 3 * cells.npts_p, cells.npts_p, 3);
    if (bodies[i].rigid) u[i] = -rigid_projection(cells, i, u[i]);  // the particle's rigid motion
  }
  check(VecRestoreArrayRead(sol, &sa));
  KSPDestroy(&ksp);
  VecDestroy(&b);
  VecDestroy(&sol);
  MatDestroy(&A);
  if (reason < 0)
    throw Error("GMRES did not converge in the velocity solve (" + std::string(KSPConvergedReasons[reason]) + " after " +
                std::to_string(its) + " iterations); raise -bics_ksp_max_it or check the viscosity ratios");
  return u;
}

}  // namespace bics::solver
