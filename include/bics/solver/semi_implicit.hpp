#pragma once
// Semi-implicit (linearly implicit Euler) steps for stiff membranes (physics.md section 7): the
// membrane load is linearized about the current shape and taken at the new one, on the frozen
// geometry of the current step:
//     (I - dt S_n J_n) d = dt u(x_n),   x_{n+1} = x_n + d,
// with S_n the single-layer operator of the current surfaces (velocity of a load; no imposed flow)
// and J_n v = (f(x_n + eps v) - f(x_n))/eps the directional derivative of the load (matrix-free,
// so every law, elastic or bending, is covered). Solved with PETSc GMRES (prefix "bics_si_").
// First order in dt, stable far beyond the explicit limit of bending and area-dilation stiffness.
// Viscosity ratio 1 and deformable cells only (a contrast would nest a second solve).
#include "bics/solver/model.hpp"

namespace bics::solver {

class SemiImplicitEuler {
 public:
  /// model: the cells; linear: a velocity solver of the same discretization and kernel with zero
  /// imposed flow (the operator S_n).
  SemiImplicitEuler(CellModel& model, VelocitySolver& linear, double gmres_rtol = 1e-8);
  void step(double dt, std::vector<sh::ShVector>& x);
  int last_iterations() const { return iterations_; }

 private:
  CellModel& model_;
  VelocitySolver& linear_;
  double rtol_;
  int iterations_ = 0;
};

}  // namespace bics::solver
