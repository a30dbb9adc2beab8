#pragma once
// Semi-implicit (linearly implicit) steps for stiff membranes (docs/theory.md section 6): the membrane
// load is linearized about the current shape, on the frozen geometry of the current step, which
// gives the approximate Jacobian W = S_n J_n of dx/dt = u(x), with S_n the single-layer operator
// of the current surfaces (velocity of a load; no imposed flow) and J_n v = (f(x_n + eps v) -
// f(x_n))/eps the directional derivative of the load (matrix-free, so every law, elastic or
// bending, is covered). Two schemes:
//   order 1, linearly implicit Euler:  (I - dt W) k = u(x_n),  x_{n+1} = x_n + dt k;
//   order 2, ROS2 (Verwer, Spee, Blom & Hundsdorfer 1999), gamma = 1 + 1/sqrt(2):
//     (I - gamma dt W) k1 = u(x_n),  (I - gamma dt W) k2 = u(x_n + dt k1) - 2 k1,
//     x_{n+1} = x_n + dt (3 k1 + k2)/2,
//   a Rosenbrock-W method: second order for any W (so for the frozen-geometry one), L-stable.
// Each linear system is solved with PETSc GMRES (prefix "bics_si_"). Both are stable far beyond
// the explicit limit of bending and area-dilation stiffness. Viscosity ratio 1 and deformable
// cells only (a contrast would nest a second solve).
//
#include <Eigen/Dense>
#include <memory>

#include "bics/solver/krylov.hpp"
#include "bics/solver/model.hpp"

namespace bics::solver {

struct SemiImplicitOptions {
  int order = 1;  // 1: linearly implicit Euler; 2: ROS2 (second order, L-stable)
  double gmres_rtol = 1e-8;
  int max_iterations = 200;
  int precondition_every = 0;  // steps between rebuilds of the per-cell preconditioner; 0: none
};

class SemiImplicit {
 public:
  /// model: the cells; linear: a velocity solver of the same discretization and kernel with zero
  /// imposed flow (the operator S_n).
  SemiImplicit(CellModel& model, VelocitySolver& linear, SemiImplicitOptions o = {});
  ~SemiImplicit();
  /// One step of size dt.
  void step(double dt, std::vector<sh::ShVector>& x);
  /// GMRES iterations of the last step (both stages for ROS2).
  int last_iterations() const { return iterations_; }

 private:
  void build_preconditioner(double dt, const std::vector<sh::ShVector>& x, const std::vector<sh::ShVector>& f0);

  CellModel& model_;
  VelocitySolver& linear_;
  SemiImplicitOptions o_;
  kernels::FreeSpaceKernel free_space_;
  std::unique_ptr<VelocitySolver> self_;        // single-cell solver for the preconditioner's blocks
  std::vector<Eigen::MatrixXd> single_layers_;  // per cell: its own single layer, load -> velocity coefficients
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> blocks_;
  std::unique_ptr<GmresSolver> gmres_;  // made on the first step, kept for the run
  int since_build_ = 0;                 // steps since the single-layer matrices were built
  int iterations_ = 0;
};

}  // namespace bics::solver
