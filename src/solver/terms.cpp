#include "terms.hpp"

#include "bics/kernels/two_wall_spectral.hpp"

#include <numbers>

#include "bics/util/log.hpp"

namespace bics::solver::detail {

namespace {
constexpr double inv8pi = 1.0 / (8.0 * std::numbers::pi);
const kernels::FreeSpaceKernel free_space;

// Calls body(cell, rows) for each run of consecutive sources owned by one cell.
template <class F>
void for_each_source_block(const std::vector<int>& owner, F&& body) {
  std::size_t s0 = 0;
  while (s0 < owner.size()) {
    std::size_t s1 = s0;
    while (s1 < owner.size() && owner[s1] == owner[s0]) ++s1;
    body(owner[s0], Eigen::seqN(Eigen::Index(s0), Eigen::Index(s1 - s0)));
    s0 = s1;
  }
}

// acc += the kernel sum of one block of sources (single layer: q; double layer: normals and m)
void kernel_sum(const kernels::Kernel& k, Layer layer, const Points& x, const Points& y, const Points& n,
                const Points& q, Points& acc) {
  if (layer == Layer::single)
    k.stokeslet(x, y, q, acc);
  else
    k.stresslet(x, y, n, q, acc);
}

// The own cell's free-space part by the singular quadrature (docs/boundary-integrals.md).
class SelfSingular final : public Term {
 public:
  std::string name() const override { return "self, singular"; }
  void add(const Context& ctx, const Cells& cells, const Density& d, std::size_t i, Points& u) const override {
    log::Scope scope(log::event("QuadSingular"));
    if (d.layer == Layer::single) {
      if (!cells.body[i].rigid) u += ctx.singular.single_layer(cells.on_p[i], d.local[i]);
    } else if (cells.c[i] != 0.0) {
      u += cells.c[i] * ctx.singular.double_layer(cells.on_p[i], d.local[i]);
    }
  }
};

// The own cell's share of the kernel's regular remainder (G - S), smooth at coincident points, by
// the smooth rule on the upsampled grid (kernels that do not split their remainder).
class SelfRegular final : public Term {
 public:
  std::string name() const override { return "self, regular remainder"; }
  unsigned grids() const override { return grid_bit(kUpsampled); }
  void add(const Context& ctx, const Cells& cells, const Density& d, std::size_t i, Points& u) const override {
    log::Scope scope(log::event("FarField"));
    const int gi = cells.first_global + int(i);
    if (d.skip(cells, gi)) return;
    const SourceGrid& g = cells.grid[kUpsampled];
    for_each_source_block(g.owner, [&](int gj, auto rows) {
      if (gj != gi) return;
      Points acc = Points::Zero(u.rows(), 3);
      if (d.layer == Layer::single)
        ctx.kernel.regular_stokeslet(cells.xt[i], g.y(rows, Eigen::all), d.q[kUpsampled](rows, Eigen::all), acc);
      else
        ctx.kernel.regular_stresslet(cells.xt[i], g.y(rows, Eigen::all), g.n(rows, Eigen::all),
                                     d.q[kUpsampled](rows, Eigen::all), acc);
      u += acc * inv8pi;
    });
  }
};

// The other cells by the smooth rule on their upsampled grids, each at its periodic image nearest
// the target cell: the whole kernel, or its free-space part when the walls have terms of their own.
class FarField final : public Term {
 public:
  explicit FarField(const kernels::Kernel& k) : k_(k) {}
  std::string name() const override { return "other cells, far field (" + k_.name() + ")"; }
  unsigned grids() const override { return grid_bit(kUpsampled); }
  void add(const Context& ctx, const Cells& cells, const Density& d, std::size_t i, Points& u) const override {
    log::Scope scope(log::event("FarField"));
    const int gi = cells.first_global + int(i);
    const SourceGrid& g = cells.grid[kUpsampled];
    Points acc = Points::Zero(u.rows(), 3);
    for_each_source_block(g.owner, [&](int gj, auto rows) {
      if (gj == gi || d.skip(cells, gj) || ctx.beyond_cutoff(cells, d, gi, gj)) return;
      const Points y = g.y(rows, Eigen::all).rowwise() + ctx.shift(cells, gi, gj);
      kernel_sum(k_, d.layer, cells.xt[i], y, g.n(rows, Eigen::all), d.q[kUpsampled](rows, Eigen::all), acc);
    });
    u += acc * inv8pi;
  }

 private:
  const kernels::Kernel& k_;
};

// For targets closer to another cell than its near zone (four spacings of its upsampled grid), the
// free-space part of that cell's layer evaluated near-singularly (quadrature/near.hpp) in place of
// the smooth rule: adds the near-singular value minus the smooth rule's.
class NearSingular final : public Term {
 public:
  std::string name() const override { return "other cells, near-singular correction"; }
  unsigned grids() const override { return grid_bit(kUpsampled); }
  void add(const Context& ctx, const Cells& cells, const Density& d, std::size_t i, Points& u) const override {
    log::Scope scope(log::event("FarField"));
    const int gi = cells.first_global + int(i);
    const SourceGrid& g = cells.grid[kUpsampled];
    const Points& xt = cells.xt[i];
    for_each_source_block(g.owner, [&](int gj, auto rows) {
      if (gj == gi || d.skip(cells, gj) || ctx.apart(cells, gi, gj, cells.near_zone_all[gj])) return;
      const Eigen::RowVector3d sh = ctx.shift(cells, gi, gj);
      const Points y = g.y(rows, Eigen::all).rowwise() + sh;
      const double zone2 = cells.near_zone_all[gj] * cells.near_zone_all[gj];
      std::vector<Eigen::Index> in;
      for (Eigen::Index t = 0; t < xt.rows(); ++t)
        if ((y.rowwise() - xt.row(t)).rowwise().squaredNorm().minCoeff() < zone2) in.push_back(t);
      if (in.empty()) return;
      const Points sub = xt(in, Eigen::all);
      Points smooth = Points::Zero(sub.rows(), 3);
      kernel_sum(free_space, d.layer, sub, y, g.n(rows, Eigen::all), d.q[kUpsampled](rows, Eigen::all), smooth);
      const quadrature::NearField& nf = ctx.near_field(cells, gj);
      const Points local = sub.rowwise() - sh;
      Points r;
      if (d.layer == Layer::single) {
        cells.near_targets += int(sub.rows());
        r = nf.single_layer(d.all[gj], local);
      } else {
        r = cells.c_all[gj] * nf.double_layer(d.all[gj], local);
      }
      r -= smooth * inv8pi;
      for (std::size_t k = 0; k < in.size(); ++k) u.row(in[k]) += r.row(Eigen::Index(k));
    });
  }
};

// The Blake images of both walls, closed form but singular just beyond the walls: from every cell
// (the own one too) on its image grid.
class WallImages final : public Term {
 public:
  std::string name() const override { return "walls, Blake images"; }
  unsigned grids() const override { return grid_bit(kImage); }
  void add(const Context& ctx, const Cells& cells, const Density& d, std::size_t i, Points& u) const override {
    log::Scope scope(log::event("FarField"));
    const int gi = cells.first_global + int(i);
    const SourceGrid& g = cells.grid[kImage];
    Points acc = Points::Zero(u.rows(), 3);
    for_each_source_block(g.owner, [&](int gj, auto rows) {
      if (d.skip(cells, gj) || ctx.beyond_cutoff(cells, d, gi, gj)) return;
      const Points y = g.y(rows, Eigen::all).rowwise() + ctx.shift(cells, gi, gj);
      if (d.layer == Layer::single)
        ctx.kernel.image_stokeslet(cells.xt[i], y, d.q[kImage](rows, Eigen::all), acc);
      else
        ctx.kernel.image_stresslet(cells.xt[i], y, g.n(rows, Eigen::all), d.q[kImage](rows, Eigen::all), acc);
    });
    u += acc * inv8pi;
  }
};

// The walls' smooth part, G minus the Stokeslet and both Blake images (with every other periodic
// image, for periodic kernels): from every cell on its order-p grid, at targets on the order-q_wall
// grid brought to the order-p grid by its spherical-harmonic expansion (docs/walls.md).
// The walls' smooth part is summed at the targets of the order-q_wall grid when it is coarser than
// p (numerics.wall_order): the targets, and the sum brought to the order-p points through its
// spherical-harmonic expansion.
bool coarse_wall_targets(const Context& ctx) { return ctx.tw.grid().order() != ctx.d.p; }
const Points& wall_targets(const Context& ctx, const Cells& cells, std::size_t i) {
  return coarse_wall_targets(ctx) ? cells.xt_w[i] : cells.xt[i];
}
Points to_order_p(const Context& ctx, const Points& acc) {
  if (!coarse_wall_targets(ctx)) return acc;
  const sh::ShVector c = ctx.tw.analyze(quadrature::to_grid(acc, ctx.tw.grid().nlat(), ctx.tw.grid().nlon()));
  return quadrature::to_points(ctx.tp.synthesize(sh::resample(c, ctx.d.p)));
}

class WallSmooth final : public Term {
 public:
  std::string name() const override { return "walls, smooth part"; }
  unsigned grids() const override { return grid_bit(kOrderP); }
  void add(const Context& ctx, const Cells& cells, const Density& d, std::size_t i, Points& u) const override {
    log::Scope scope(log::event("FarField"));
    const int gi = cells.first_global + int(i);
    const SourceGrid& g = cells.grid[kOrderP];
    const Points& x = wall_targets(ctx, cells, i);
    Points acc = Points::Zero(x.rows(), 3);
    for_each_source_block(g.owner, [&](int gj, auto rows) {
      if (d.skip(cells, gj)) return;
      const Points y = g.y(rows, Eigen::all).rowwise() + ctx.shift(cells, gi, gj);
      if (d.layer == Layer::single)
        ctx.kernel.smooth_stokeslet(x, y, d.q[kOrderP](rows, Eigen::all), acc);
      else
        ctx.kernel.smooth_stresslet(x, y, g.n(rows, Eigen::all), d.q[kOrderP](rows, Eigen::all), acc);
    });
    u += to_order_p(ctx, acc) * inv8pi;
  }
};

// The walls' smooth part by the Ewald-type split (kernels/two_wall_spectral.hpp): the single
// layer's field H of all sources at once (a non-uniform FFT along the walls, Chebyshev nodes
// across), read at each cell's points, minus the near image's screened singularities D^F pair by
// pair; the double layer by the table, as WallSmooth.
class WallSmoothSpectral final : public Term {
 public:
  explicit WallSmoothSpectral(const kernels::TwoWallSpectralSum& sum) : sum_(sum) {}
  std::string name() const override { return "walls, smooth part (spectral)"; }
  unsigned grids() const override { return grid_bit(kOrderP); }
  void prepare(const Context&, const Cells& cells, const Density& d) const override {
    if (d.layer != Layer::single) return;
    log::Scope scope(log::event("WallSmoothSpectral"));
    field_ = sum_.spread(cells.grid[kOrderP].y, d.q[kOrderP]);
  }
  void add(const Context& ctx, const Cells& cells, const Density& d, std::size_t i, Points& u) const override {
    if (d.layer != Layer::single) return table_.add(ctx, cells, d, i, u);
    log::Scope scope(log::event("WallSmoothSpectral"));
    const int gi = cells.first_global + int(i);
    const SourceGrid& g = cells.grid[kOrderP];
    const Points& x = wall_targets(ctx, cells, i);
    Points acc = Points::Zero(x.rows(), 3);
    sum_.interpolate(field_, x, acc);
    for_each_source_block(g.owner, [&](int gj, auto rows) {
      if (d.skip(cells, gj) || ctx.beyond_cutoff(cells, d, gi, gj)) return;
      const Points y = g.y(rows, Eigen::all).rowwise() + ctx.shift(cells, gi, gj);
      sum_.subtract_near(x, y, d.q[kOrderP](rows, Eigen::all), acc);
    });
    u += to_order_p(ctx, acc) * inv8pi;
  }

 private:
  const kernels::TwoWallSpectralSum& sum_;
  WallSmooth table_;
  mutable kernels::TwoWallSpectralSum::Field field_;
};
}  // namespace

Eigen::RowVector3d Context::shift(const Cells& cells, int gi, int gj) const {
  if (gi == gj) return Eigen::RowVector3d::Zero();
  return kernel.lattice_shift(cells.center_all[gi] - cells.center_all[gj]).transpose();
}

bool Context::apart(const Cells& cells, int gi, int gj, double dist) const {
  const Eigen::Vector3d c = cells.center_all[gi] - cells.center_all[gj] - shift(cells, gi, gj).transpose();
  return c.norm() - cells.radius_all[gi] - cells.radius_all[gj] > dist;
}

const quadrature::NearField& Context::near_field(const Cells& cells, int gj) const {
  auto it = cells.near.find(gj);
  if (it != cells.near.end()) return *it->second;
  const double delta = quadrature::default_near_zone(surface::Surface(tnear, cells.x_all[gj]));
  auto nf = std::make_unique<quadrature::NearField>(singular, tnear, cells.x_all[gj], delta);
  return *cells.near.emplace(gj, std::move(nf)).first->second;
}

std::vector<std::unique_ptr<Term>> make_terms(const kernels::Kernel& kernel, const Discretization& d) {
  std::vector<std::unique_ptr<Term>> t;
  t.push_back(std::make_unique<SelfSingular>());
  const bool split = kernel.splits_regular_part();
  t.push_back(std::make_unique<FarField>(split ? static_cast<const kernels::Kernel&>(free_space) : kernel));
  if (d.near_singular) t.push_back(std::make_unique<NearSingular>());
  if (split) {
    t.push_back(std::make_unique<WallImages>());
    if (kernel.spectral_smooth())
      t.push_back(std::make_unique<WallSmoothSpectral>(*kernel.spectral_smooth()));
    else
      t.push_back(std::make_unique<WallSmooth>());
  } else if (kernel.has_regular_part()) {
    t.push_back(std::make_unique<SelfRegular>());
  }
  return t;
}

unsigned grids_needed(const std::vector<std::unique_ptr<Term>>& terms) {
  unsigned g = 0;
  for (const auto& t : terms) g |= t->grids();
  return g;
}

}  // namespace bics::solver::detail
