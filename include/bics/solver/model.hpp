#pragma once
// Cells, their membranes and the velocity solver as one right-hand side dx/dt = u(x), and the
// explicit Runge-Kutta steps that advance it (docs/theory.md section 6).
#include <functional>
#include <memory>
#include <vector>

#include "bics/membrane/membrane.hpp"
#include "bics/solver/velocity.hpp"

namespace bics::solver {

struct CellSpec {
  std::unique_ptr<membrane::Membrane> membrane;  // null: no membrane load (clean interface, rigid body)
  Body body;                                     // fluid (viscosity ratio) or rigid
  // An interface without a reference state (a drop): only its normal velocity moves the shape,
  // so its points move with u.n n, which keeps the parametrization from being sheared by the
  // tangential (tank-treading) motion on long runs. Membranes need the full velocity.
  bool normal_motion = false;
};

class CellModel {
 public:
  CellModel(VelocitySolver& solver, std::vector<CellSpec> cells);

  std::size_t size() const { return cells_.size(); }
  /// Order p of the cell shapes.
  int order() const { return solver_.discretization().p; }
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

/// Error-controlled Bogacki-Shampine 3(2) steps: the third-order solution is kept, the embedded
/// second-order one estimates the error e = max over cells and coefficients of
/// |x3 - x2|/(atol + rtol |x3|). A step with e <= 1 is accepted; otherwise (or if anything is not
/// finite) it is rejected and the state is left exactly as it was. The next dt is
/// dt 0.9 e^(-1/3), limited to [dt/5, 2 dt] and [dt_min, dt_max].
struct AdaptiveOptions {
  double rtol = 1e-4, atol = 1e-6;
  double dt_min = 1e-9, dt_max = 1.0;
};

struct StepReport {
  bool accepted = false;
  double dt_used = 0, dt_next = 0, error = 0;
};

class AdaptiveRk23 {
 public:
  explicit AdaptiveRk23(AdaptiveOptions o = {});
  /// One attempt from t with step dt; x changes only if the step is accepted.
  StepReport step(const Rhs& rhs, double t, double dt, std::vector<sh::ShVector>& x);
  /// Advances from t0 to t1 (last step shortened to land on t1), starting with dt; returns the
  /// next step size. Throws bics::Error if the step size falls below dt_min.
  double advance(const Rhs& rhs, double t0, double t1, double dt, std::vector<sh::ShVector>& x);
  int accepted() const { return accepted_; }
  int rejected() const { return rejected_; }

 private:
  AdaptiveOptions o_;
  int accepted_ = 0, rejected_ = 0;
};

}  // namespace bics::solver
