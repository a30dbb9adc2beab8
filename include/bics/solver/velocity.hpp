#pragma once
// The boundary-integral velocity of all cells (physics.md section 3):
//
//   (1 + lambda_i)/2 u(x0) = u_inf(x0) + (1/8 pi) sum_j int G(x0, y) f_j(y) dA_y
//                            + sum_j (1 - lambda_j)/(8 pi) PV int T(y, x0) : u_j(y) n(y) dA_y,
//
// with f the load the membrane puts on the fluid (f = -(sigma_out - sigma_in) n, the negative of
// the traction jump), mu = 1. Self-interaction: singular quadrature of the free-space part; other
// cells: smooth quadrature on their upsampled grids; a kernel's regular remainder (walls): smooth
// quadrature for all cells, the own one included.
//
// If every lambda is 1 the velocity is an explicit integral: no linear solve, no GMRES. Otherwise
// the second-kind system is solved matrix-free with PETSc GMRES (KSP prefix "bics_": -bics_ksp_monitor,
// -bics_ksp_rtol, ...). Cells are owned by MPI ranks (each rank passes its own); the far-field
// sources are exchanged with MPI_Allgatherv, so the results do not depend on the number of ranks.
#include <petscksp.h>

#include <memory>
#include <vector>

#include "bics/kernels/kernel.hpp"
#include "bics/quadrature/singular.hpp"
#include "bics/quadrature/sources.hpp"

namespace bics::solver {

using kernels::Points;

/// Imposed flow: simple shear u_inf = rate * x * e_z (x: gradient, z: flow direction).
struct ShearFlow {
  double rate = 1.0;
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const { return {0.0, 0.0, rate * x[0]}; }
};

struct Discretization {
  int p = 12;            // order of the cell surfaces and densities
  int q_smooth = 24;     // order of the upsampled grid for the far field (other cells, regular parts)
  int q_singular = 24;   // order of the rotated grid of the singular quadrature
  double gmres_rtol = 1e-10;
  int gmres_max_it = 200;
};

class VelocitySolver {
 public:
  VelocitySolver(const kernels::Kernel& kernel, ShearFlow flow, Discretization d, MPI_Comm comm = PETSC_COMM_WORLD);
  ~VelocitySolver();
  VelocitySolver(const VelocitySolver&) = delete;
  VelocitySolver& operator=(const VelocitySolver&) = delete;

  /// Velocities at the order-p grid points of this rank's cells (shapes x, loads f of order p,
  /// viscosity ratios lambda).
  std::vector<Points> solve(const std::vector<sh::ShVector>& x, const std::vector<sh::ShVector>& f,
                            const std::vector<double>& lambda);

  /// GMRES iterations of the last solve (0 when every lambda is 1).
  int last_iterations() const { return iterations_; }
  const Discretization& discretization() const { return d_; }

 private:
  struct Cells;
  // y += the double-layer part of the operator for densities u (grid values, local cells)
  void apply_double_layer(const Cells& cells, const std::vector<Points>& u, std::vector<Points>& out) const;
  static PetscErrorCode mult(Mat A, Vec x, Vec y);

  const kernels::Kernel& kernel_;
  ShearFlow flow_;
  Discretization d_;
  MPI_Comm comm_;
  sh::ShTransform tp_, tq_;
  quadrature::SingularQuadrature singular_;
  int iterations_ = 0;
  const Cells* active_ = nullptr;  // the cells of the solve in progress (for the MatShell)
};

}  // namespace bics::solver
