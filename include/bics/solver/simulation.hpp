#pragma once
// A run: cells advanced in time by a CellModel and a stepper, with the conservation checks every
// step (docs/theory.md section 6): each cell's volume and area error against its initial values, an
// optional volume correction (a uniform normal displacement restoring the initial volume, logged
// whenever applied) and an optional spectral filter of the shapes (for long tank-treading runs).
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bics/solver/model.hpp"
#include "bics/solver/semi_implicit.hpp"

namespace bics::solver {

struct SimulationOptions {
  enum class Stepper { Heun2, Classic4, Adaptive23, SemiImplicit } stepper = Stepper::Classic4;
  double dt = 1e-3;                        // fixed step, or the first step of the adaptive scheme
  AdaptiveOptions adaptive;                // used by Adaptive23
  SemiImplicitOptions semi;                // used by SemiImplicit
  double volume_correction_above = 0;      // > 0: correct a cell whose |dV/V0| exceeds this
  std::function<double(int, int)> filter;  // optional filter sigma(l, p) applied after every step
  double volume_error_limit = 0.05;        // |dV/V0| beyond this stops the run as unstable
  int first_cell = 0;                      // global index of this rank's first cell (messages count cells from 1)
};

/// Conservation record of one cell after a step.
struct Drift {
  double volume_error, area_error;  // relative to the initial values
  bool corrected;                   // the volume correction was applied in this step
};

class Simulation {
 public:
  /// linear: for the semi-implicit stepper, a velocity solver like the model's with zero imposed flow.
  Simulation(CellModel& model, std::vector<sh::ShVector> x0, SimulationOptions o, VelocitySolver* linear = nullptr);

  /// One step (fixed) or one accepted step (adaptive; rejected attempts are retried). The adaptive
  /// stepper shortens its step so as not to pass `until` (to land on output times).
  void step(double until = INFINITY);
  double time() const { return t_; }
  int steps() const { return steps_; }
  double last_dt() const { return last_dt_; }
  const std::vector<sh::ShVector>& shapes() const { return x_; }
  const std::vector<Drift>& drift() const { return drift_; }
  /// The step size the next step will try (adaptive) or use (fixed).
  double next_dt() const { return dt_; }
  const std::vector<double>& initial_volumes() const { return V0_; }
  const std::vector<double>& initial_areas() const { return A0_; }
  /// The semi-implicit stepper (null for the explicit ones): its GMRES iterations.
  const SemiImplicit* semi_implicit() const { return semi_.get(); }
  /// Continues a run from a checkpoint: state, time, step count, next dt and the initial volumes and
  /// areas the drift is measured against.
  void restore(double t, int steps, double dt, std::vector<sh::ShVector> x, std::vector<double> V0,
               std::vector<double> A0);
  /// One line per event (volume corrections), for the run log.
  const std::vector<std::string>& log() const { return log_; }

 private:
  void check_conservation();

  CellModel& model_;
  std::unique_ptr<SemiImplicit> semi_;
  std::vector<sh::ShVector> x_;
  SimulationOptions o_;
  AdaptiveRk23 adaptive_;
  sh::ShTransform tp_;
  std::vector<double> V0_, A0_;
  std::vector<Drift> drift_;
  std::vector<std::string> log_;
  double t_ = 0, dt_, last_dt_ = 0;
  int steps_ = 0;
  double t_base_ = 0;  // fixed steps: t = t_base + (steps - steps_base) dt
  int steps_base_ = 0;
};

}  // namespace bics::solver
