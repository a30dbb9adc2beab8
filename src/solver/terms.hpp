#pragma once
// The velocity of the boundary-integral formulation (docs/boundary-integrals.md) as a list of
// interaction terms (internal to the solver). Each term is one physical part of the layer
// potentials: the own cell's singular integral, the kernel's regular remainder on the own cell,
// the far field of the other cells, the near-singular correction for targets close to another
// cell, the walls' Blake images and the walls' smooth part (periodic images included, as the
// kernel sums them). A term says on which source grids it needs the density and adds its part,
// already divided by 8 pi, at the order-p points of a target cell, for a single layer (density f)
// or a double layer (density u) alike. Each domain's kernel gets its own list (make_terms).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bics/solver/velocity.hpp"

namespace bics::solver::detail {

enum class Layer { single, double_layer };  // declared in bics/solver/velocity.hpp

/// The source grids a term can ask for.
enum Grid : unsigned {
  kUpsampled = 0,  // order q_smooth: the far field of other cells
  kImage = 1,      // per cell the upsampled or, within a wall's near zone, the near-field order: wall images
  kOrderP = 2,     // order p: the walls' smooth part
};
constexpr unsigned kNumGrids = 3;
constexpr unsigned grid_bit(Grid g) { return 1u << unsigned(g); }

/// Every rank's sources on one grid, in global cell order: positions, normals, owning cell.
struct SourceGrid {
  Points y, n;
  std::vector<int> owner;
};

/// Per-solve data of the cells: this rank's cells, and what every cell contributes as a source.
struct Cells {
  std::vector<surface::Surface> on_p;  // this rank's cells on the order-p grid
  std::vector<Points> xt;              // their order-p points (the targets)
  std::vector<Body> body;
  std::vector<double> c;  // double-layer coefficient: 1 - lambda (fluid), 1 (rigid)
  // rigid projections: area, area centroid and the matrix M = int (|r|^2 I - r r^T) dA (order-p grid)
  std::vector<double> area;
  std::vector<Eigen::Vector3d> centroid;
  std::vector<Eigen::Matrix3d> Minv;
  int first_global = 0;  // global index of this rank's first cell
  int npts_p = 0;
  // per grid: this rank's cells' quadrature (weights; image grid: its order per cell) and every
  // rank's sources
  std::vector<quadrature::SurfaceSources> src[kNumGrids];
  std::vector<int> image_order;
  SourceGrid grid[kNumGrids];
  std::vector<Points> xt_w;  // this rank's cells' targets on the q_wall grid (when q_wall != p)
  // every cell: double-layer coefficient, no single layer (rigid or zero load), near-zone width
  // (four spacings of the upsampled grid), mean source position (lattice shift of periodic kernels)
  std::vector<double> c_all;
  std::vector<bool> f_zero_all;
  std::vector<double> near_zone_all;
  std::vector<Eigen::Vector3d> center_all;
  std::vector<double> radius_all;  // the largest distance of a cell's points from that mean
  // near-singular evaluation: every cell's shape, and the near fields, made when first needed
  std::vector<sh::ShVector> x_all;
  mutable std::map<int, std::unique_ptr<quadrature::NearField>> near;
  mutable int near_targets = 0;  // targets evaluated near-singularly (single layer)
};

/// One layer's density: this rank's cells' coefficients (order p) and order-p grid values, every
/// cell's coefficients when the near-singular term needs them, and the gathered weighted density
/// on each grid a term asked for (single layer: f w, zero on rigid bodies; double layer: c u w).
struct Density {
  Layer layer = Layer::single;
  std::vector<sh::ShVector> local, all;
  Points q[kNumGrids];
  /// Sources of cell gj that carry nothing in this layer (no load; c = 0).
  bool skip(const Cells& cells, int gj) const {
    return layer == Layer::single ? bool(cells.f_zero_all[gj]) : cells.c_all[gj] == 0.0;
  }
};

/// What the terms share: the kernel, the discretization and its transforms, the singular
/// quadrature.
struct Context {
  const kernels::Kernel& kernel;
  const Discretization& d;
  const sh::ShTransform &tp, &tq, &tnear, &tw;
  const quadrature::SingularQuadrature& singular;
  /// The single layer's pair cutoff (0: none): with the spectral smooth part, beyond it the field
  /// of all sources holds a source cell's whole contribution to within the kernel's tolerance.
  double cutoff = 0.0;
  /// The lattice shift that brings source cell gj nearest target cell gi (periodic kernels).
  Eigen::RowVector3d shift(const Cells& cells, int gi, int gj) const;
  /// Whether every point of cell gj (at its image nearest gi) is further than dist from every
  /// point of cell gi, by their bounding spheres.
  bool apart(const Cells& cells, int gi, int gj, double dist) const;
  /// Whether the single layer of cell gj reaches cell gi through the field alone (beyond cutoff).
  bool beyond_cutoff(const Cells& cells, const Density& density, int gi, int gj) const {
    return cutoff > 0.0 && density.layer == Layer::single && gi != gj && apart(cells, gi, gj, cutoff);
  }
  /// The near field of global cell gj, made on first use.
  const quadrature::NearField& near_field(const Cells& cells, int gj) const;
};

class Term {
 public:
  virtual ~Term() = default;
  virtual std::string name() const = 0;
  /// The grids (bits of grid_bit) on which this term needs sources and densities.
  virtual unsigned grids() const { return 0; }
  /// Before the cells' add: what a term makes once from all sources of this density (a fast sum's
  /// field); nothing by default.
  virtual void prepare(const Context&, const Cells&, const Density&) const {}
  /// u += this term's velocity at the order-p points of this rank's cell i.
  virtual void add(const Context& ctx, const Cells& cells, const Density& density, std::size_t i, Points& u) const = 0;
};

/// The terms of a domain: the singular self part and the far field of other cells always; the
/// near-singular correction when enabled; then by the kernel's regular remainder: none (free
/// space), the whole remainder on the upsampled grids (one wall), or the walls' images and smooth
/// part on their own grids (two walls).
std::vector<std::unique_ptr<Term>> make_terms(const kernels::Kernel& kernel, const Discretization& d);

/// The grids any of the terms needs.
unsigned grids_needed(const std::vector<std::unique_ptr<Term>>& terms);

}  // namespace bics::solver::detail
