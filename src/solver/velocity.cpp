#include "bics/solver/velocity.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include "bics/kernels/two_wall_spectral.hpp"
#include "bics/solver/krylov.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"
#include "bics/util/mpi.hpp"
#include "terms.hpp"

namespace bics::solver {

using detail::Cells;
using detail::Density;
using detail::Layer;

namespace {
constexpr double inv8pi = 1.0 / (8.0 * std::numbers::pi);

using mpi::allgather;

Points allgather_rows(const Points& local, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (size == 1) return local;
  const std::vector<double> all = allgather(local.data(), int(local.size()), comm);
  return Eigen::Map<const Points>(all.data(), Eigen::Index(all.size() / 3), 3);
}

// The coefficient vectors of every cell on every rank, in global order.
std::vector<sh::ShVector> allgather_coeffs(const std::vector<sh::ShVector>& local, int p, MPI_Comm comm) {
  const int per = 3 * sh::num_lm(p) * 2;
  std::vector<double> buf(local.size() * per);
  for (std::size_t i = 0; i < local.size(); ++i)
    for (int c = 0; c < 3; ++c)
      std::copy_n(reinterpret_cast<const double*>(local[i][c].c.data()), 2 * sh::num_lm(p),
                  buf.data() + i * per + c * 2 * sh::num_lm(p));
  const std::vector<double> all = allgather(buf.data(), int(buf.size()), comm);
  std::vector<sh::ShVector> out(all.size() / per, {sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)});
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int c = 0; c < 3; ++c)
      std::copy_n(all.data() + i * per + c * 2 * sh::num_lm(p), 2 * sh::num_lm(p),
                  reinterpret_cast<double*>(out[i][c].c.data()));
  return out;
}

Points stack_rows(const std::vector<Points>& parts) {
  Eigen::Index n = 0;
  for (const auto& p : parts) n += p.rows();
  Points all(n, 3);
  Eigen::Index r = 0;
  for (const auto& p : parts) {
    all.middleRows(r, p.rows()) = p;
    r += p.rows();
  }
  return all;
}

// The gathered rows of every cell's part of per-cell blocks.
Points gathered(const std::vector<Points>& parts, MPI_Comm comm) { return allgather_rows(stack_rows(parts), comm); }
}  // namespace

VelocitySolver::VelocitySolver(const kernels::Kernel& kernel, ShearFlow flow, Discretization d, MPI_Comm comm)
    : kernel_(kernel),
      flow_(flow),
      d_(d),
      comm_(comm),
      tp_(d.p),
      tq_(d.q_smooth),
      tnear_(d.q_near > 0 ? d.q_near : 4 * d.p),
      tw_(d.q_wall > 0 ? d.q_wall : d.p),
      singular_(d.p, d.q_singular),
      terms_(detail::make_terms(kernel, d)),
      grids_(detail::grids_needed(terms_)),
      pair_cutoff_(d.pair_cutoff && kernel.spectral_smooth() ? kernel.spectral_smooth()->cutoff() : 0.0) {
  require(d.q_wall == 0 || (d.q_wall >= 2 && d.q_wall <= d.p),
          "velocity solver: the smooth wall part's order must lie in [2, p] (0: p)");
  require(d.q_smooth >= d.p, "velocity solver: the upsampled order must be at least p");
  require(d.q_near == 0 || d.q_near >= d.q_smooth, "velocity solver: the near-field order must be at least q_smooth");
}

VelocitySolver::~VelocitySolver() = default;

Cells VelocitySolver::make_cells(const std::vector<sh::ShVector>& x, const std::vector<sh::ShVector>& f,
                                 const std::vector<Body>& bodies) const {
  using detail::grid_bit;
  const std::size_t nc = x.size();
  const unsigned grids = grids_ | grid_bit(detail::kUpsampled);  // the upsampled grid also gives near zones, centres
  Cells cells;
  cells.npts_p = tp_.grid().size();
  cells.body = bodies;
  // global indexing of cells: each rank owns a contiguous block, in rank order
  int nlocal = int(nc), first = 0, ncells = 0, rank = 0;
  MPI_Exscan(&nlocal, &first, 1, MPI_INT, MPI_SUM, comm_);
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) first = 0;
  MPI_Allreduce(&nlocal, &ncells, 1, MPI_INT, MPI_SUM, comm_);
  cells.first_global = first;
  log::Scope scope(log::event("CellGeometry"));
  std::vector<double> c_local, area_local, zero_local;
  for (std::size_t i = 0; i < nc; ++i) {
    require(x[i][0].p == d_.p && f[i][0].p == d_.p, "velocity solver: shapes and loads must be of order p");
    cells.on_p.emplace_back(tp_, x[i]);
    const surface::Surface& s = cells.on_p.back();
    cells.xt.push_back(quadrature::to_points(s.position()));
    cells.c.push_back(bodies[i].rigid ? 1.0 : 1.0 - bodies[i].lambda);
    const double A = s.area();
    Eigen::Vector3d c;
    for (int k = 0; k < 3; ++k) c[k] = s.integrate(s.position()[k]) / A;
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    if (bodies[i].rigid) {
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) M(a, b) = -s.integrate((s.position()[a] - c[a]) * (s.position()[b] - c[b]));
      const double tr = -M.trace();
      M += tr * Eigen::Matrix3d::Identity();
    }
    cells.area.push_back(A);
    cells.centroid.push_back(c);
    cells.Minv.push_back(bodies[i].rigid ? Eigen::Matrix3d(M.inverse()) : Eigen::Matrix3d::Zero());
    // the quadrature of each grid
    cells.src[detail::kUpsampled].push_back(quadrature::surface_sources(surface::Surface(tq_, x[i])));
    const quadrature::SurfaceSources& sq = cells.src[detail::kUpsampled].back();
    if (grids & grid_bit(detail::kImage)) {
      // the images of a point at distance d from a wall lie 2d beyond it: the fine grid when that is
      // within the near zone (four spacings of the upsampled grid), as for the free-space part
      double dmin = INFINITY;
      for (Eigen::Index k = 0; k < sq.x.rows(); ++k)
        dmin = std::min(dmin, kernel_.wall_distance(sq.x.row(k).transpose()));
      const double zone = 4.0 * std::sqrt(sq.w.sum() / double(sq.x.rows()));
      const sh::ShTransform& t = 2.0 * dmin < zone ? tnear_ : tq_;
      cells.image_order.push_back(t.grid().order());
      cells.src[detail::kImage].push_back(quadrature::surface_sources(surface::Surface(t, x[i])));
    }
    if (grids & grid_bit(detail::kOrderP)) {
      // the smooth part's sources always on the order-p grid with the full shape and load: truncated
      // to a coarser degree, a cell's force and stresslet would change, and with them its far
      // field, the Hele-Shaw dipoles of all its periodic images; only the targets go coarse
      cells.src[detail::kOrderP].push_back(quadrature::surface_sources(s));
      const int pw = tw_.grid().order();
      if (pw != d_.p)
        cells.xt_w.push_back(quadrature::to_points(surface::Surface(tw_, sh::resample(x[i], pw)).position()));
    }
    c_local.push_back(cells.c[i]);
    area_local.push_back(sq.w.sum());
    // no single layer: a rigid body, or a load that is exactly zero (a probe, solver/probe.hpp),
    // whose targets may then lie anywhere, in another such body too
    bool zero = bodies[i].rigid;
    if (!zero) {
      zero = true;
      for (int k = 0; k < 3; ++k)
        for (const auto& z : f[i][k].c) zero = zero && z == 0.0;
    }
    zero_local.push_back(zero ? 1.0 : 0.0);
  }
  // every rank's sources on each grid
  for (unsigned g = 0; g < detail::kNumGrids; ++g) {
    if (!(grids & (1u << g))) continue;
    std::vector<Points> ys, ns;
    std::vector<int> owner;
    for (std::size_t i = 0; i < nc; ++i) {
      ys.push_back(cells.src[g][i].x);
      ns.push_back(cells.src[g][i].n);
      owner.insert(owner.end(), std::size_t(cells.src[g][i].x.rows()), first + int(i));
    }
    cells.grid[g].y = gathered(ys, comm_);
    cells.grid[g].n = gathered(ns, comm_);
    cells.grid[g].owner = allgather(owner, comm_);
  }
  cells.c_all = allgather(c_local, comm_);
  const std::vector<double> area_all = allgather(area_local, comm_);
  const std::vector<double> zero_all = allgather(zero_local, comm_);
  cells.f_zero_all.assign(ncells, false);
  cells.near_zone_all.resize(ncells);
  for (int j = 0; j < ncells; ++j) {
    cells.f_zero_all[j] = zero_all[j] != 0.0;
    cells.near_zone_all[j] = 4.0 * std::sqrt(area_all[j] / tq_.grid().size());
  }
  const detail::SourceGrid& up = cells.grid[detail::kUpsampled];
  cells.center_all.assign(ncells, Eigen::Vector3d::Zero());
  std::vector<int> count(ncells, 0);
  for (std::size_t s = 0; s < up.owner.size(); ++s) {
    cells.center_all[up.owner[s]] += up.y.row(Eigen::Index(s)).transpose();
    ++count[up.owner[s]];
  }
  for (int j = 0; j < ncells; ++j) cells.center_all[j] /= std::max(count[j], 1);
  // bounding radii, from the upsampled grid's points and 2 % more for the surface between them
  cells.radius_all.assign(ncells, 0.0);
  for (std::size_t s = 0; s < up.owner.size(); ++s) {
    const int j = up.owner[s];
    cells.radius_all[j] =
        std::max(cells.radius_all[j], (up.y.row(Eigen::Index(s)).transpose() - cells.center_all[j]).norm());
  }
  for (double& r : cells.radius_all) r *= 1.02;
  if (d_.near_singular) cells.x_all = allgather_coeffs(x, d_.p, comm_);
  return cells;
}

Density VelocitySolver::density(const Cells& cells, Layer layer, std::vector<sh::ShVector> coeffs,
                                const std::vector<Points>& on_p, const std::vector<double>& scale) const {
  using detail::grid_bit;
  const std::size_t nc = coeffs.size();
  const unsigned grids = grids_;
  Density d;
  d.layer = layer;
  if (d_.near_singular) d.all = allgather_coeffs(coeffs, d_.p, comm_);
  std::vector<Points> q[detail::kNumGrids];
  for (std::size_t i = 0; i < nc; ++i) {
    if (grids & grid_bit(detail::kUpsampled)) {
      const Points v = quadrature::to_points(tq_.synthesize(sh::resample(coeffs[i], d_.q_smooth)));
      q[detail::kUpsampled].push_back(quadrature::weighted(v, cells.src[detail::kUpsampled][i].w) * scale[i]);
    }
    if (grids & grid_bit(detail::kImage)) {
      const int order = cells.image_order[i];
      const sh::ShTransform& t = order == tq_.grid().order() ? tq_ : tnear_;
      const Points v = quadrature::to_points(t.synthesize(sh::resample(coeffs[i], order)));
      q[detail::kImage].push_back(quadrature::weighted(v, cells.src[detail::kImage][i].w) * scale[i]);
    }
    if (grids & grid_bit(detail::kOrderP))
      q[detail::kOrderP].push_back(quadrature::weighted(on_p[i], cells.src[detail::kOrderP][i].w) * scale[i]);
  }
  for (unsigned g = 0; g < detail::kNumGrids; ++g)
    if (grids & (1u << g)) d.q[g] = gathered(q[g], comm_);
  d.local = std::move(coeffs);
  return d;
}

std::vector<Points> VelocitySolver::layer_potential(const Cells& cells, const Density& density) const {
  const detail::Context ctx{kernel_, d_, tp_, tq_, tnear_, tw_, singular_, pair_cutoff_};
  std::vector<Points> u(cells.on_p.size());
  for (const auto& t : terms_) t->prepare(ctx, cells, density);
  for (std::size_t i = 0; i < u.size(); ++i) {
    u[i] = Points::Zero(cells.npts_p, 3);
    for (const auto& t : terms_) t->add(ctx, cells, density, i, u[i]);
  }
  return u;
}

void VelocitySolver::apply(const Cells& cells, const double* xa, double* ya) const {
  // fluid rows: (1 + lambda)/2 u - sum c DL[u]; rigid rows: (1/2 + P) psi + sum c DL[psi] (their
  // right-hand side is -b); DL[u_j] the double layer of cell j, c_j = 1 - lambda_j or 1 (rigid)
  const std::size_t nc = cells.on_p.size();
  std::vector<Points> u(nc);
  std::vector<sh::ShVector> uc(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    u[i] = Eigen::Map<const Points>(xa + i * 3 * cells.npts_p, cells.npts_p, 3);
    uc[i] = tp_.analyze(quadrature::to_grid(u[i], tp_.grid().nlat(), tp_.grid().nlon()));
  }
  const std::vector<Points> dl = layer_potential(cells, density(cells, Layer::double_layer, std::move(uc), u, cells.c));
  for (std::size_t i = 0; i < nc; ++i) {
    const Points own = cells.body[i].rigid ? Points(0.5 * u[i] + rigid_projection(cells, i, u[i]))
                                           : Points(0.5 * (1.0 + cells.body[i].lambda) * u[i]);
    Eigen::Map<Points>(ya + i * 3 * cells.npts_p, cells.npts_p, 3) =
        cells.body[i].rigid ? Points(own + dl[i]) : Points(own - dl[i]);
  }
}

std::vector<Points> VelocitySolver::solve(const std::vector<sh::ShVector>& x, const std::vector<sh::ShVector>& f,
                                          const std::vector<double>& lambda) {
  std::vector<Body> bodies;
  for (double l : lambda) bodies.push_back(Body::fluid(l));
  return solve(x, f, bodies);
}

Points VelocitySolver::rigid_projection(const detail::Cells& cells, std::size_t i, const Points& psi) const {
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
  const Cells cells = make_cells(x, f, bodies);
  // the single layer's density: the loads, none on rigid bodies
  std::vector<sh::ShVector> fl = f;
  std::vector<Points> fp(nc);
  std::vector<double> scale(nc, 1.0);
  for (std::size_t i = 0; i < nc; ++i) {
    if (bodies[i].rigid) fl[i] = {sh::ShCoeffs(d_.p), sh::ShCoeffs(d_.p), sh::ShCoeffs(d_.p)}, scale[i] = 0.0;
    fp[i] = quadrature::to_points(tp_.synthesize(fl[i]));
  }
  // rigid bodies with a prescribed force or torque: centroid, force, torque (three rows each)
  std::vector<Points> cs;
  for (std::size_t i = 0; i < nc; ++i)
    if (bodies[i].rigid && (bodies[i].force.norm() > 0 || bodies[i].torque.norm() > 0)) {
      Points c(3, 3);
      c.row(0) = cells.centroid[i].transpose();
      c.row(1) = bodies[i].force.transpose();
      c.row(2) = bodies[i].torque.transpose();
      cs.push_back(c);
    }
  const Points completion_all = gathered(cs, comm_);
  for (Eigen::Index r = 0; r < completion_all.rows(); r += 3)
    require(completion_all.row(r + 2).norm() == 0.0 || !kernel_.has_regular_part(),
            "a prescribed torque needs the rotlet of the domain; only free space provides it (set the torque to zero)");

  // right-hand side: u_inf + single layers + completion flows of rigid bodies with prescribed F, L
  cells.near_targets = 0;
  std::vector<Points> rhs = layer_potential(cells, density(cells, Layer::single, std::move(fl), fp, scale));
  near_targets_ = cells.near_targets;
  for (std::size_t i = 0; i < nc; ++i) {
    const Points& xt = cells.xt[i];
    Points acc = Points::Zero(xt.rows(), 3);
    for (Eigen::Index t = 0; t < xt.rows(); ++t) rhs[i].row(t) += flow_(xt.row(t).transpose()).transpose();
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
    rhs[i] += acc * inv8pi;
  }

  bool any_contrast = false;
  for (double c : cells.c_all) any_contrast = any_contrast || (c != 0.0);
  iterations_ = 0;
  if (!any_contrast) return rhs;  // explicit: no linear solve

  // second-kind system with GMRES on a MatShell
  log::Scope scope(log::event("GMRES"));
  const std::size_t per = std::size_t(3) * cells.npts_p;
  std::vector<double> b(nc * per), sol;
  for (std::size_t i = 0; i < nc; ++i)  // rigid rows carry -b (see apply)
    Eigen::Map<Points>(b.data() + i * per, cells.npts_p, 3) = bodies[i].rigid ? Points(-rhs[i]) : rhs[i];
  sol = b;  // initial guess: the lambda = 1 velocity
  // the Mat and KSP are made once and kept while the number of unknowns stays (a run's cells)
  if (!gmres_ || gmres_->local_size() != PetscInt(nc * per))
    gmres_ = std::make_unique<GmresSolver>(comm_, "bics_", PetscInt(nc * per), false, d_.gmres_rtol, d_.gmres_max_it);
  const KrylovResult r = gmres_->solve([&](const double* in, double* out) { apply(cells, in, out); }, b, sol);
  iterations_ = r.iterations;
  if (!r.converged)
    throw Error("GMRES did not converge in the velocity solve (" + r.reason + " after " + std::to_string(r.iterations) +
                " iterations); raise -bics_ksp_max_it or check the viscosity ratios");
  std::vector<Points> u(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    u[i] = Eigen::Map<const Points>(sol.data() + i * per, cells.npts_p, 3);
    if (bodies[i].rigid) u[i] = -rigid_projection(cells, i, u[i]);  // the particle's rigid motion
  }
  return u;
}

}  // namespace bics::solver
