#include "bics/solver/velocity.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include "bics/solver/krylov.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"
#include "bics/util/mpi.hpp"

namespace bics::solver {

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
      std::copy_n(reinterpret_cast<const double*>(local[i][c].c.data()), 2 * sh::num_lm(p), buf.data() + i * per + c * 2 * sh::num_lm(p));
  const std::vector<double> all = allgather(buf.data(), int(buf.size()), comm);
  std::vector<sh::ShVector> out(all.size() / per, {sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)});
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int c = 0; c < 3; ++c)
      std::copy_n(all.data() + i * per + c * 2 * sh::num_lm(p), 2 * sh::num_lm(p), reinterpret_cast<double*>(out[i][c].c.data()));
  return out;
}

// Splits the targets xt into those closer than threshold to the points ys and the rest, and calls
// far(subset) and near(subset), each returning one row per target of its subset, to fill acc.
template <class Far, class Near>
void split_near(const Points& xt, const Points& ys, double threshold, bool enabled, Far&& far, Near&& near, Points& acc) {
  std::vector<Eigen::Index> in, out;
  for (Eigen::Index t = 0; t < xt.rows(); ++t) {
    const double d2 = enabled ? (ys.rowwise() - xt.row(t)).rowwise().squaredNorm().minCoeff() : INFINITY;
    (d2 < threshold * threshold ? in : out).push_back(t);
  }
  if (in.empty()) {
    acc += far(xt);
    return;
  }
  if (!out.empty()) {
    const Points r = far(Points(xt(out, Eigen::all)));
    for (std::size_t k = 0; k < out.size(); ++k) acc.row(out[k]) += r.row(Eigen::Index(k));
  }
  const Points r = near(Points(xt(in, Eigen::all)));
  for (std::size_t k = 0; k < in.size(); ++k) acc.row(in[k]) += r.row(Eigen::Index(k));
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
  std::vector<surface::Surface> on_p;   // each cell on the order-p grid
  std::vector<quadrature::SurfaceSources> src;
  std::vector<Body> body;
  std::vector<double> c;         // double-layer coefficient: 1 - lambda (fluid), 1 (rigid)
  // rigid projections: area, area centroid and the matrix M = int (|r|^2 I - r r^T) dA (order-p grid)
  std::vector<double> area;
  std::vector<Eigen::Vector3d> centroid;
  std::vector<Eigen::Matrix3d> Minv;
  // global far-field source list (all ranks' cells, upsampled), with owner cell ids
  Points y_all, n_all;
  std::vector<int> owner_all;  // global cell index of each source
  int first_global = 0;        // global index of this rank's first cell
  std::vector<double> c_all;  // double-layer coefficient of every global cell
  int npts_p = 0;
  // near-singular evaluation: every cell's shape and load coefficients, near-zone widths (four
  // spacings of the upsampled grid), and the near fields, made when first needed
  std::vector<sh::ShVector> x_all, f_all;
  std::vector<double> near_zone_all;
  std::vector<bool> f_zero_all;  // bodies without a single layer (rigid, or zero load)
  mutable std::map<int, std::unique_ptr<quadrature::NearField>> near;
  // kernels that split their regular part (Kernel::splits_regular_part): the wall images on an
  // image grid per cell (the near-field order for a cell within its near zone of a wall, else the
  // upsampled order), the smooth part from the order-p grid at targets on the order-q_wall grid
  // (default p)
  bool split = false;
  std::vector<int> image_order;                          // this rank's cells
  std::vector<quadrature::SurfaceSources> src_img, src_p;  // this rank's cells; src_p on the order-p grid
  std::vector<Points> xt_w;                              // this rank's cells' targets on the q_wall grid
  Points yi_all, ni_all, yp_all, np_all;                 // gathered
  std::vector<int> owner_i, owner_p;
  // every cell's mean source position, for the lattice shift of periodic kernels
  std::vector<Eigen::Vector3d> center_all;
};

namespace {
const kernels::FreeSpaceKernel free_space;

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
}  // namespace

Eigen::RowVector3d VelocitySolver::shift(const Cells& cells, int gi, int gj) const {
  if (gi == gj) return Eigen::RowVector3d::Zero();
  return kernel_.lattice_shift(cells.center_all[gi] - cells.center_all[gj]).transpose();
}

void VelocitySolver::add_wall_part(const Cells& cells, std::size_t i, const Points& xt, const Points& qi_all,
                                   const Points& qp_all, bool double_layer, Points& acc) const {
  // images on each cell's image grid, the smooth part from sources on the order-p grid (sums of
  // kernel x weight) at targets on the order-q_wall grid, brought to the order-p grid by its
  // spherical-harmonic expansion; each source cell at its periodic image nearest the target cell
  // (periodic kernels)
  const int gi = cells.first_global + int(i);
  auto skip = [&](int gj) { return double_layer ? cells.c_all[gj] == 0.0 : bool(cells.f_zero_all[gj]); };
  for_each_source_block(cells.owner_i, [&](int gj, auto rows) {
    if (skip(gj)) return;
    const Points y = cells.yi_all(rows, Eigen::all).rowwise() + shift(cells, gi, gj);
    if (double_layer) kernel_.image_stresslet(xt, y, cells.ni_all(rows, Eigen::all), qi_all(rows, Eigen::all), acc);
    else kernel_.image_stokeslet(xt, y, qi_all(rows, Eigen::all), acc);
  });
  const bool coarse = tw_.grid().order() != d_.p;
  const Points& xw = coarse ? cells.xt_w[i] : xt;
  Points accw = coarse ? Points::Zero(xw.rows(), 3) : Points();
  Points& a = coarse ? accw : acc;
  for_each_source_block(cells.owner_p, [&](int gj, auto rows) {
    if (skip(gj)) return;
    const Points y = cells.yp_all(rows, Eigen::all).rowwise() + shift(cells, gi, gj);
    if (double_layer) kernel_.smooth_stresslet(xw, y, cells.np_all(rows, Eigen::all), qp_all(rows, Eigen::all), a);
    else kernel_.smooth_stokeslet(xw, y, qp_all(rows, Eigen::all), a);
  });
  if (coarse) {
    const sh::ShVector c = tw_.analyze(quadrature::to_grid(accw, tw_.grid().nlat(), tw_.grid().nlon()));
    acc += quadrature::to_points(tp_.synthesize(sh::resample(c, d_.p)));
  }
}

VelocitySolver::VelocitySolver(const kernels::Kernel& kernel, ShearFlow flow, Discretization d, MPI_Comm comm)
    : kernel_(kernel), flow_(flow), d_(d), comm_(comm), tp_(d.p), tq_(d.q_smooth),
      tnear_(d.q_near > 0 ? d.q_near : 4 * d.p), tw_(d.q_wall > 0 ? d.q_wall : d.p), singular_(d.p, d.q_singular) {
  require(d.q_wall == 0 || (d.q_wall >= 2 && d.q_wall <= d.p),
          "velocity solver: the smooth wall part's order must lie in [2, p] (0: p)");
  require(d.q_smooth >= d.p, "velocity solver: the upsampled order must be at least p");
  require(d.q_near == 0 || d.q_near >= d.q_smooth, "velocity solver: the near-field order must be at least q_smooth");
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
  Points mi_all, mp_all;
  if (cells.split) {
    std::vector<Points> mi(nc), mp(nc);
    for (std::size_t i = 0; i < nc; ++i) {
      const sh::ShTransform& t = cells.image_order[i] == tq_.grid().order() ? tq_ : tnear_;
      const Points ui = quadrature::to_points(t.synthesize(sh::resample(uc[i], cells.image_order[i])));
      mi[i] = quadrature::weighted(ui, cells.src_img[i].w) * cells.c[i];
      mp[i] = quadrature::weighted(u[i], cells.src_p[i].w) * cells.c[i];
    }
    mi_all = allgather_rows(stack_rows(mi), comm_);
    mp_all = allgather_rows(stack_rows(mp), comm_);
  }
  const std::vector<sh::ShVector> uc_all = d_.near_singular ? allgather_coeffs(uc, d_.p, comm_) : std::vector<sh::ShVector>{};
  for (std::size_t i = 0; i < nc; ++i) {
    const int gi = cells.first_global + int(i);
    if (cells.c[i] != 0.0) {
      log::Scope scope(log::event("QuadSingular"));
      out[i] += cells.c[i] * singular_.double_layer(cells.on_p[i], uc[i]);
    }
    log::Scope scope(log::event("FarField"));
    Points acc = Points::Zero(out[i].rows(), 3), direct = Points::Zero(out[i].rows(), 3);
    const Points xt = quadrature::to_points(cells.on_p[i].position());
    for_each_source_block(cells.owner_all, [&](int gj, auto rows) {
      if (cells.c_all[gj] == 0.0) return;
      const Eigen::RowVector3d sh = shift(cells, gi, gj);
      const Points ys = cells.y_all(rows, Eigen::all).rowwise() + sh, ns = cells.n_all(rows, Eigen::all), ms = m_all(rows, Eigen::all);
      if (gj == gi) {  // the own body: only the kernel's regular remainder (the singular part is above)
        if (kernel_.has_regular_part() && !cells.split) kernel_.regular_stresslet(xt, ys, ns, ms, acc);
        return;
      }
      split_near(
          xt, ys, cells.near_zone_all[gj], d_.near_singular,
          [&](const Points& sub) {
            Points r = Points::Zero(sub.rows(), 3);
            (cells.split ? static_cast<const kernels::Kernel&>(free_space) : kernel_).stresslet(sub, ys, ns, ms, r);
            return Points(r * inv8pi);
          },
          [&](const Points& sub) {
            Points r = cells.c_all[gj] * near_field(cells, gj).double_layer(uc_all[gj], Points(sub.rowwise() - sh));
            if (kernel_.has_regular_part() && !cells.split) {
              Points g = Points::Zero(sub.rows(), 3);
              kernel_.regular_stresslet(sub, ys, ns, ms, g);
              r += g * inv8pi;
            }
            return r;
          },
          direct);
    });
    if (cells.split) add_wall_part(cells, i, xt, mi_all, mp_all, true, acc);
    out[i] += acc * inv8pi + direct;
  }
}

const quadrature::NearField& VelocitySolver::near_field(const Cells& cells, int gj) const {
  auto it = cells.near.find(gj);
  if (it != cells.near.end()) return *it->second;
  const double delta = quadrature::default_near_zone(surface::Surface(tnear_, cells.x_all[gj]));
  auto nf = std::make_unique<quadrature::NearField>(singular_, tnear_, cells.x_all[gj], delta);
  return *cells.near.emplace(gj, std::move(nf)).first->second;
}

void VelocitySolver::apply(const Cells& cells, const double* xa, double* ya) const {
  const std::size_t nc = cells.on_p.size();
  std::vector<Points> u(nc), out(nc), dl(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    u[i] = Eigen::Map<const Points>(xa + i * 3 * cells.npts_p, cells.npts_p, 3);
    // fluid: (1 + lambda)/2 u; rigid: (1/2 + P) psi
    out[i] = cells.body[i].rigid ? Points(0.5 * u[i] + rigid_projection(cells, i, u[i]))
                                 : Points(0.5 * (1.0 + cells.body[i].lambda) * u[i]);
    dl[i] = Points::Zero(cells.npts_p, 3);
  }
  apply_double_layer(cells, u, dl);
  // fluid rows: A u - sum c DL; rigid rows: (1/2 + P) psi + sum c DL (their right-hand side is -b)
  for (std::size_t i = 0; i < nc; ++i)
    Eigen::Map<Points>(ya + i * 3 * cells.npts_p, cells.npts_p, 3) = cells.body[i].rigid ? Points(out[i] + dl[i]) : Points(out[i] - dl[i]);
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
      cells.src.push_back(quadrature::surface_sources(surface::Surface(tq_, x[i])));  // upsampled grid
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
  Points y_local(0, 3), n_local(0, 3), q_local(0, 3);
  std::vector<int> owner_local;                // the global cell of each upsampled source point
  std::vector<double> c_local, area_local;     // per local cell: double-layer coefficient, area
  Points completion_local(0, 3);  // per rigid body: centroid, force, torque (three rows)
  {
    std::vector<Points> ys, ns, qs, cs;
    for (std::size_t i = 0; i < nc; ++i) {
      Points fq = quadrature::to_points(tq_.synthesize(sh::resample(f[i], d_.q_smooth)));
      if (bodies[i].rigid) fq.setZero();  // a rigid body carries no membrane load
      ys.push_back(cells.src[i].x);
      ns.push_back(cells.src[i].n);
      qs.push_back(quadrature::weighted(fq, cells.src[i].w));
      owner_local.insert(owner_local.end(), std::size_t(cells.src[i].x.rows()), first + int(i));
      c_local.push_back(cells.c[i]);
      area_local.push_back(cells.src[i].w.sum());
      if (bodies[i].rigid && (bodies[i].force.norm() > 0 || bodies[i].torque.norm() > 0)) {
        Points c(3, 3);
        c.row(0) = cells.centroid[i].transpose();
        c.row(1) = bodies[i].force.transpose();
        c.row(2) = bodies[i].torque.transpose();
        cs.push_back(c);
      }
    }
    y_local = stack_rows(ys);
    n_local = stack_rows(ns);
    q_local = stack_rows(qs);
    completion_local = stack_rows(cs);
  }
  // wall images and smooth part (kernels that split their regular part)
  cells.split = kernel_.splits_regular_part();
  Points qi_all, qp_all;
  if (cells.split) {
    std::vector<Points> yi, ni, qi, yp, np, qp;
    std::vector<int> oi, op;  // the global cell of each image-grid and order-p source point
    for (std::size_t i = 0; i < nc; ++i) {
      const quadrature::SurfaceSources& sq = cells.src[i];
      double dmin = INFINITY;
      for (Eigen::Index k = 0; k < sq.x.rows(); ++k) dmin = std::min(dmin, kernel_.wall_distance(sq.x.row(k).transpose()));
      // the images of a point at distance d from a wall lie 2d beyond it: the fine grid when that is
      // within the near zone (four spacings of the upsampled grid), as for the free-space part
      const double zone = 4.0 * std::sqrt(sq.w.sum() / double(sq.x.rows()));
      const sh::ShTransform& t = 2.0 * dmin < zone ? tnear_ : tq_;
      cells.image_order.push_back(t.grid().order());
      cells.src_img.push_back(quadrature::surface_sources(surface::Surface(t, x[i])));
      // the smooth part's sources always on the order-p grid with the full shape and load: truncated
      // to a coarser degree, a cell's force and stresslet would change, and with them its far
      // field, the Hele-Shaw dipoles of all its periodic images; only the targets go coarse
      cells.src_p.push_back(quadrature::surface_sources(cells.on_p[i]));
      const int pw = tw_.grid().order();
      if (pw != d_.p)
        cells.xt_w.push_back(quadrature::to_points(surface::Surface(tw_, sh::resample(x[i], pw)).position()));
      Points fi = quadrature::to_points(t.synthesize(sh::resample(f[i], t.grid().order())));
      Points fp = quadrature::to_points(tp_.synthesize(f[i]));
      if (bodies[i].rigid) fi.setZero(), fp.setZero();
      yi.push_back(cells.src_img[i].x);
      ni.push_back(cells.src_img[i].n);
      qi.push_back(quadrature::weighted(fi, cells.src_img[i].w));
      yp.push_back(cells.src_p[i].x);
      np.push_back(cells.src_p[i].n);
      qp.push_back(quadrature::weighted(fp, cells.src_p[i].w));
      oi.insert(oi.end(), std::size_t(yi.back().rows()), first + int(i));
      op.insert(op.end(), std::size_t(yp.back().rows()), first + int(i));
    }
    cells.yi_all = allgather_rows(stack_rows(yi), comm_);
    cells.ni_all = allgather_rows(stack_rows(ni), comm_);
    cells.yp_all = allgather_rows(stack_rows(yp), comm_);
    cells.np_all = allgather_rows(stack_rows(np), comm_);
    qi_all = allgather_rows(stack_rows(qi), comm_);
    qp_all = allgather_rows(stack_rows(qp), comm_);
    cells.owner_i = allgather(oi, comm_);
    cells.owner_p = allgather(op, comm_);
  }
  cells.y_all = allgather_rows(y_local, comm_);
  cells.n_all = allgather_rows(n_local, comm_);
  const Points q_all = allgather_rows(q_local, comm_);
  const Points completion_all = allgather_rows(completion_local, comm_);
  // cells own contiguous blocks of global ids in rank order, so per-cell arrays gather in global order
  cells.owner_all = allgather(owner_local, comm_);
  cells.c_all = allgather(c_local, comm_);
  const std::vector<double> area_all = allgather(area_local, comm_);
  cells.center_all.assign(ncells, Eigen::Vector3d::Zero());
  std::vector<int> count(ncells, 0);
  for (std::size_t s = 0; s < cells.owner_all.size(); ++s) {
    cells.center_all[cells.owner_all[s]] += cells.y_all.row(Eigen::Index(s)).transpose();
    ++count[cells.owner_all[s]];
  }
  for (int j = 0; j < ncells; ++j) cells.center_all[j] /= std::max(count[j], 1);
  // near-singular data: every cell's coefficients, near-zone widths, zero-load flags
  near_targets_ = 0;
  {
    std::vector<sh::ShVector> fl = f;
    for (std::size_t i = 0; i < nc; ++i)
      if (bodies[i].rigid) fl[i] = {sh::ShCoeffs(d_.p), sh::ShCoeffs(d_.p), sh::ShCoeffs(d_.p)};
    if (d_.near_singular) {
      cells.x_all = allgather_coeffs(x, d_.p, comm_);
      cells.f_all = allgather_coeffs(fl, d_.p, comm_);
    }
    cells.near_zone_all.resize(ncells);
    for (int j = 0; j < ncells; ++j) cells.near_zone_all[j] = 4.0 * std::sqrt(area_all[j] / tq_.grid().size());
    std::vector<double> zero_local(nc);
    // no single layer: a rigid body, or a load that is exactly zero (a probe, solver/probe.hpp),
    // whose targets may then lie anywhere, in another such body too
    for (std::size_t i = 0; i < nc; ++i) {
      bool zero = bodies[i].rigid;
      if (!zero) {
        zero = true;
        for (int c = 0; c < 3; ++c)
          for (const auto& z : f[i][c].c) zero = zero && z == 0.0;
      }
      zero_local[i] = zero ? 1.0 : 0.0;
    }
    const std::vector<double> zero_all = allgather(zero_local.data(), int(nc), comm_);
    cells.f_zero_all.assign(ncells, false);
    for (int j = 0; j < ncells; ++j) cells.f_zero_all[j] = zero_all[j] != 0.0;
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
    Points acc = Points::Zero(xt.rows(), 3), direct = Points::Zero(xt.rows(), 3);
    for_each_source_block(cells.owner_all, [&](int gj, auto rows) {
      const Eigen::RowVector3d sh = shift(cells, gi, gj);
      const Points ys = cells.y_all(rows, Eigen::all).rowwise() + sh, qs = q_all(rows, Eigen::all);
      if (gj == gi) {
        if (kernel_.has_regular_part() && !cells.split) kernel_.regular_stokeslet(xt, ys, qs, acc);
        return;
      }
      if (cells.f_zero_all[gj]) return;  // a body without load has no single layer
      split_near(
          xt, ys, cells.near_zone_all[gj], d_.near_singular,
          [&](const Points& sub) {
            Points r = Points::Zero(sub.rows(), 3);
            (cells.split ? static_cast<const kernels::Kernel&>(free_space) : kernel_).stokeslet(sub, ys, qs, r);
            return Points(r * inv8pi);
          },
          [&](const Points& sub) {
            near_targets_ += int(sub.rows());
            Points r = near_field(cells, gj).single_layer(cells.f_all[gj], Points(sub.rowwise() - sh));
            if (kernel_.has_regular_part() && !cells.split) {
              Points g = Points::Zero(sub.rows(), 3);
              kernel_.regular_stokeslet(sub, ys, qs, g);
              r += g * inv8pi;
            }
            return r;
          },
          direct);
    });
    if (cells.split) add_wall_part(cells, i, xt, qi_all, qp_all, false, acc);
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
    rhs[i] = u + acc * inv8pi + direct;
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
