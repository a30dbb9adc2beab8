#pragma once
// The boundary-integral velocity of all cells (docs/theory.md section 3):
//
//   (1 + lambda_i)/2 u(x0) = u_inf(x0) + (1/8 pi) sum_j int G(x0, y) f_j(y) dA_y
//                            + sum_j (1 - lambda_j)/(8 pi) PV int T(y, x0) : u_j(y) n(y) dA_y,
//
// with f the load the membrane puts on the fluid (f = -(sigma_out - sigma_in) n, the negative of
// the traction jump), mu = 1. Self-interaction: singular quadrature of the free-space part plus the
// smooth quadrature of the kernel's regular remainder (walls), if any; other cells: the whole kernel
// by smooth quadrature on their upsampled grids, except for targets closer to another body than
// four spacings of its upsampled grid, whose free-space part is evaluated near-singularly
// (quadrature/near.hpp). Each of these parts is an interaction term (src/solver/terms.hpp), and
// the single-layer right-hand side and the double-layer operator are the same sum of the domain's
// terms over different densities.
//
// Rigid particles (Power & Miranda 1987, completed double layer): the flow of particle r is a double
// layer of density psi_r plus a Stokeslet and a rotlet at its centroid carrying its prescribed force F
// and torque L (zero for free particles); it moves with the rigid motion -P[psi_r], P the L2 projection
// onto rigid motions, and psi_r solves (1/2 + K + P) psi_r + (other bodies' layers) = -(u_inf + ...).
//
// If every lambda is 1 and no body is rigid, the velocity is an explicit integral: no linear solve, no
// GMRES. Otherwise the second-kind system is solved matrix-free with PETSc GMRES (KSP prefix "bics_":
// -bics_ksp_monitor, -bics_ksp_rtol, ...). Cells are owned by MPI ranks (each rank passes its own); the far-field
// sources are exchanged with MPI_Allgatherv, so the results do not depend on the number of ranks.
#include <petscksp.h>

#include <memory>
#include <vector>

#include "bics/kernels/kernel.hpp"
#include "bics/quadrature/near.hpp"
#include "bics/quadrature/singular.hpp"
#include "bics/quadrature/sources.hpp"
#include "bics/solver/krylov.hpp"

namespace bics::solver {

using kernels::Points;
namespace detail {
enum class Layer;
struct Cells;
struct Density;
class Term;
}  // namespace detail

/// Imposed flow: simple shear u_inf = rate * x * e_z (x: gradient, z: flow direction).
struct ShearFlow {
  double rate = 1.0;
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const { return {0.0, 0.0, rate * x[0]}; }
};

/// What kind of body a cell is, and its parameters in the velocity solve.
struct Body {
  double lambda = 1.0;  // viscosity ratio (fluid bodies)
  bool rigid = false;   // rigid particle: no membrane load, moves rigidly
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();  // prescribed (rigid)
  static Body fluid(double lambda = 1.0) {
    return Body{lambda, false, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  }
  static Body rigid_particle(const Eigen::Vector3d& F = Eigen::Vector3d::Zero(),
                             const Eigen::Vector3d& L = Eigen::Vector3d::Zero()) {
    return Body{1.0, true, F, L};
  }
};

struct Discretization {
  int p = 12;                 // order of the cell surfaces and densities
  int q_smooth = 24;          // order of the upsampled grid for the far field (other cells, regular parts)
  int q_singular = 24;        // order of the rotated grid of the singular quadrature
  int q_near = 0;             // order of the near-field grid (0: 4p); see quadrature/near.hpp
  int q_wall = 0;             // order of the grid for the smooth part of a wall kernel, sources and
                              // targets (0: p); docs/walls.md "The smooth part on a coarser grid"
  bool near_singular = true;  // interpolate along the normal for targets close to another body
  bool pair_cutoff = true;    // with a spectral smooth wall part: the single layer of cells further
                              // apart than its cutoff through the field alone (docs/walls.md)
  double gmres_rtol = 1e-10;
  int gmres_max_it = 200;
};

class VelocitySolver {
 public:
  VelocitySolver(const kernels::Kernel& kernel, ShearFlow flow, Discretization d, MPI_Comm comm = PETSC_COMM_WORLD);
  ~VelocitySolver();
  VelocitySolver(const VelocitySolver&) = delete;
  VelocitySolver& operator=(const VelocitySolver&) = delete;

  /// Velocities at the order-p grid points of this rank's cells (shapes x, loads f of order p; the
  /// loads of rigid bodies are ignored).
  std::vector<Points> solve(const std::vector<sh::ShVector>& x, const std::vector<sh::ShVector>& f,
                            const std::vector<Body>& bodies);
  /// The same for fluid bodies given by their viscosity ratios.
  std::vector<Points> solve(const std::vector<sh::ShVector>& x, const std::vector<sh::ShVector>& f,
                            const std::vector<double>& lambda);

  /// GMRES iterations of the last solve (0 when every lambda is 1 and nothing is rigid).
  int last_iterations() const { return iterations_; }
  /// Targets evaluated near-singularly in the last solve (single-layer pass).
  int last_near_targets() const { return near_targets_; }
  const Discretization& discretization() const { return d_; }
  const kernels::Kernel& kernel() const { return kernel_; }
  MPI_Comm comm() const { return comm_; }

 private:
  // the solve's cells and sources on the grids the terms need
  detail::Cells make_cells(const std::vector<sh::ShVector>& x, const std::vector<sh::ShVector>& f,
                           const std::vector<Body>& bodies) const;
  // one layer's density (order-p coefficients and grid values of this rank's cells, each cell's
  // source scale) on every grid the terms need
  detail::Density density(const detail::Cells& cells, detail::Layer layer, std::vector<sh::ShVector> coeffs,
                          const std::vector<Points>& on_p, const std::vector<double>& scale) const;
  // the layer potential at this rank's cells' order-p points: the sum of the terms
  std::vector<Points> layer_potential(const detail::Cells& cells, const detail::Density& density) const;
  // the operator of the second-kind system on this rank's unknowns
  void apply(const detail::Cells& cells, const double* in, double* out) const;
  // the L2 projection of a density on cell i onto rigid motions, at its grid points
  Points rigid_projection(const detail::Cells& cells, std::size_t i, const Points& psi) const;

  const kernels::Kernel& kernel_;
  ShearFlow flow_;
  Discretization d_;
  MPI_Comm comm_;
  sh::ShTransform tp_, tq_, tnear_, tw_;  // tw_: the smooth wall part's grid (order q_wall)
  quadrature::SingularQuadrature singular_;
  std::vector<std::unique_ptr<detail::Term>> terms_;  // the domain's interaction terms (solver/terms.hpp)
  unsigned grids_ = 0;                                // the source grids the terms need (bits of detail::Grid)
  double pair_cutoff_ = 0.0;  // the single layer's pair cutoff (0: none; Discretization::pair_cutoff)
  int iterations_ = 0, near_targets_ = 0;
  std::unique_ptr<GmresSolver> gmres_;  // made on the first solve that needs it
};

}  // namespace bics::solver
