#pragma once
// Cells, their membranes and the velocity solver as one right-hand side dx/dt = u(x), and the
// explicit Runge-Kutta steps that advance it (physics.md section 7).
#include <functional>
#include <memory>
#include <vector>

#include "bics/membrane/membrane.hpp"
#include "bics/solver/velocity.hpp"

namespace bics::solver {

struct CellSpec {
  std::unique_ptr<membrane::Membrane> membrane;  // null: no membrane load (passive interface)
  double lambda = 1.0;                            // viscosity ratio mu_in/mu
};

class CellModel {
 public:
  CellModel(VelocitySolver& solver, std::vector<CellSpec> cells);

  std::size_t size() const { return cells_.size(); }
  const CellSpec& cell(std::size_t i) const { return cells_[i]; }
  /// Loads (order p) of the cells with shapes x.
  std::vector<sh::ShVector> loads(const std::vector<sh::ShVector>& x) const;
  /// Surface velocities of the cells with shapes x, as coefficients of order p.
  std::vector<sh::ShVector> velocity(const std::vector<sh::ShVector>& x);
  int last_iterations() const { return solver_.last_iterations(); }

 private:
  VelocitySolver& solver_;
  std::vector<CellSpec> cells_;
  sh::ShTransform tp_;
};

/// dx/dt = rhs(t, x) for the cells' coefficients.
using Rhs = std::function<std::vector<sh::ShVector>(double t, const std::vector<sh::ShVector>& x)>;

enum class RkScheme { Heun2, Classic4 };

/// One explicit Runge-Kutta step of size dt (Heun's second-order or the classical fourth-order method).
void rk_step(RkScheme scheme, const Rhs& rhs, double t, double dt, std::vector<sh::ShVector>& x);

}  // namespace bics::solver
