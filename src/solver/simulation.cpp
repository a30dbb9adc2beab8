#include "bics/solver/simulation.hpp"

#include <cmath>
#include <sstream>

#include "bics/util/error.hpp"

namespace bics::solver {

Simulation::Simulation(CellModel& model, std::vector<sh::ShVector> x0, SimulationOptions o, VelocitySolver* linear)
    : model_(model), x_(std::move(x0)), o_(std::move(o)), adaptive_(o_.adaptive), tp_(model.order()), dt_(o_.dt) {
  require(o_.dt > 0, "time step dt must be positive");
  require(x_.size() == model.size(), "simulation: one initial shape per cell");
  for (const auto& x : x_) {
    const surface::Surface s(tp_, x);
    V0_.push_back(s.volume());
    A0_.push_back(s.area());
  }
  drift_.assign(x_.size(), Drift{0, 0, false});
  if (o_.stepper == SimulationOptions::Stepper::SemiImplicit) {
    require(linear != nullptr, "the semi-implicit stepper needs a linear velocity solver (zero imposed flow)");
    semi_ = std::make_unique<SemiImplicit>(model, *linear, o_.semi);
  }
}

void Simulation::step(double until) {
  const Rhs rhs = [&](double, const std::vector<sh::ShVector>& y) { return model_.velocity(y); };
  switch (o_.stepper) {
    case SimulationOptions::Stepper::Heun2:
      rk_step(RkScheme::Heun2, rhs, t_, dt_, x_);
      last_dt_ = dt_;
      break;
    case SimulationOptions::Stepper::Classic4:
      rk_step(RkScheme::Classic4, rhs, t_, dt_, x_);
      last_dt_ = dt_;
      break;
    case SimulationOptions::Stepper::SemiImplicit:
      semi_->step(dt_, x_);
      last_dt_ = dt_;
      break;
    case SimulationOptions::Stepper::Adaptive23: {
      for (;;) {
        const double tried = std::min(dt_, std::max(until - t_, o_.adaptive.dt_min));
        const StepReport r = adaptive_.step(rhs, t_, tried, x_);
        dt_ = r.dt_next;
        if (r.accepted) {
          last_dt_ = tried;
          break;
        }
        if (tried <= o_.adaptive.dt_min * (1 + 1e-12))
          throw Error("adaptive time stepping: the step fell to dt_min at t = " + std::to_string(t_) +
                      "; the run is unstable or too stiff for explicit steps");
      }
      break;
    }
  }
  ++steps_;
  // fixed steps: the time as a product, not a sum, so that it does not drift from the output
  // times over long runs (20000 sums of 0.02 miss t = 400 by more than 1e-12)
  if (o_.stepper == SimulationOptions::Stepper::Adaptive23)
    t_ += last_dt_;
  else
    t_ = t_base_ + (steps_ - steps_base_) * dt_;
  if (o_.filter)
    for (auto& x : x_)
      for (auto& c : x) c.filter([&](int l) { return o_.filter(l, c.p); });
  check_conservation();
}

void Simulation::restore(double t, int steps, double dt, std::vector<sh::ShVector> x, std::vector<double> V0,
                         std::vector<double> A0) {
  require(
      x.size() == x_.size() && V0.size() == x_.size() && A0.size() == x_.size(),
      "restart: the checkpoint holds " + std::to_string(x.size()) + " cells, the scene " + std::to_string(x_.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    require(x[i][0].p == tp_.order(), "restart: the checkpoint's order p differs from the scene's");
    bool finite = std::isfinite(V0[i]) && std::isfinite(A0[i]);
    for (const auto& comp : x[i]) finite = finite && comp.c.allFinite();
    require(finite, "restart: the state to continue from is not finite (cell " +
                        std::to_string(o_.first_cell + int(i) + 1) + " at t = " + std::to_string(t) +
                        "); it was written by a run that had already gone unstable; " +
                        "continue from an earlier checkpoint");
  }
  t_ = t_base_ = t;
  steps_ = steps_base_ = steps;
  dt_ = dt;
  x_ = std::move(x);
  V0_ = std::move(V0);
  A0_ = std::move(A0);
  check_conservation();
}

void Simulation::check_conservation() {
  for (std::size_t i = 0; i < x_.size(); ++i) {
    surface::Surface s(tp_, x_[i]);
    double V = s.volume();
    if (!std::isfinite(V) || !std::isfinite(s.area()))
      throw Error("cell " + std::to_string(o_.first_cell + int(i) + 1) + " became non-finite at t = " +
                  std::to_string(t_) + " (step " + std::to_string(steps_) + "); reduce dt or raise p");
    drift_[i].corrected = false;
    if (o_.volume_correction_above > 0 && std::abs(V / V0_[i] - 1) > o_.volume_correction_above) {
      // uniform normal displacement h with A h = V0 - V (first order), applied to the coefficients
      const double h = (V0_[i] - V) / s.area();
      sh::GridVector n = s.normal();
      for (int c = 0; c < 3; ++c) n[c] *= h;
      const sh::ShVector dn = tp_.analyze(n);
      for (int c = 0; c < 3; ++c) x_[i][c].c += dn[c].c;
      const double Vnew = surface::Surface(tp_, x_[i]).volume();
      std::ostringstream msg;
      msg.precision(3);
      msg << "t = " << t_ << ": cell " << o_.first_cell + int(i) + 1 << " volume corrected, error " << std::scientific
          << V / V0_[i] - 1 << " -> " << Vnew / V0_[i] - 1 << " (normal shift " << h << ")";
      log_.push_back(msg.str());
      drift_[i].corrected = true;
      s = surface::Surface(tp_, x_[i]);
      V = Vnew;
    }
    drift_[i].volume_error = V / V0_[i] - 1;
    if (std::abs(drift_[i].volume_error) > o_.volume_error_limit)
      throw Error(
          "the run went unstable at t = " + std::to_string(t_) + " (step " + std::to_string(steps_) + "): cell " +
          std::to_string(o_.first_cell + int(i) + 1) + " changed its volume by " +
          std::to_string(100 * drift_[i].volume_error) +
          (semi_ ? std::string(
                       "%; either the semi-implicit step is too large for the membrane's nonlinearity (reduce dt) "
                       "or the shape is under-resolved (raise p; bics run --from a checkpoint continues at a "
                       "higher p): if a smaller dt goes wrong at the same time, it is p")
                 : std::string("%; the step is beyond the explicit stability limit of the membrane (stiff for large "
                               "area moduli C and small Ca): reduce dt, or use the adaptive or a semi-implicit "
                               "integrator")));
    drift_[i].area_error = s.area() / A0_[i] - 1;
  }
}

}  // namespace bics::solver
