#pragma once
// The pair-interaction study between two walls (what `bics pair` runs). For each gap W two cells
// start on the mid-plane: capsules (reduced volume 0.98, neo-Hookean or Skalak with area dilation
// C, capillary number Ca in G_s units, reduced bending modulus, axis along the flow), RBCs
// (reduced volume 0.64, the same membrane, lying flat: axis normal to the walls) or rigid spheres
// (the control: no migration, no membrane); they start at (-dX, 0, -dZ/2) and (dX, 0, dZ/2) with
// dZ = dz0 W and dX = dx0, in a periodic box (dZ is the minimum image) or a laterally unbounded
// gap. They are advanced until the stationary distance is known: with the rule fit until the
// limit of dZ(t) from its first maximum on (the pair overshoots its distance), fitted every strain
// unit (diagnostics::LimitEstimator), has an error bar within `accuracy` of itself while dX has
// stayed positive over the last fit window (diagnostics::fit_rule_stationary); with the
// window rules range and mean by diagnostics::judge; or until t_max (then reported as not
// stationary).
//
// Outputs in the study's directory: pair.csv (W/R, dZ0/R, dZ0/W, dX0/R, sign of dX0, strain
// units, wall seconds, stationary, dZ0's error bar in R), and per gap orbit-W<W>.csv (t, dX, dZ,
// volume and area errors, written as it grows), scene-W<W>.toml (the scene that ran) and
// state-W<W>.h5 (a checkpoint, every strain unit and at the end). A gap already in pair.csv is
// skipped, an unfinished one continues from its state (a not stationary one too when t_max is
// raised), so an interrupted study continues where it stopped.
#include <mpi.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bics/diagnostics/stationarity.hpp"

namespace bics::studies {

enum class PairRule { fit, range, mean };

/// Everything that defines a pair study's runs and its stopping rule (validated by the caller:
/// bics pair's options)
struct PairOptions {
  std::string model = "capsule";  // capsule, rbc or rigid
  std::string law = "neo-hookean", integrator = "rk4";
  std::string wall_smooth;  // table or spectral, resolved (used in a periodic box)
  double Ca = 0.15, C = 200.0, bending = 2.4e-3;
  int p = 6, wall_order = 0, load_upsample = 0, precondition_every = 0;  // 0: the scene's defaults
  double dt = 0.02, gmres_rtol = 1e-10;
  bool gmres_rtol_given = false;  // rigid spheres take gmres_rtol always, membranes only when given
  double volume_correction = 0.0;
  double dz0 = 1.2, dx0 = 0.05;  // the start: dZ in units of W, dX in R
  std::vector<double> box;       // Ly, Lz; empty: a laterally unbounded gap
  double t_max = 200.0;
  PairRule rule = PairRule::fit;
  double accuracy = 0.01, fit_window = 20.0;  // the fit rule
  diagnostics::WindowRule window_rule;        // the range and mean rules
  long max_steps = -1;                        // stop after that many steps (> 0), the gap's state saved
};

/// the scene of gap W (TOML), all but its t_end (t_max may be raised when a study is continued)
std::string pair_scene(const PairOptions& o, double W);
/// "W3.50": the gap in the names of its files
std::string gap_tag(double W);

class PairStudy {
 public:
  /// reads the table of an earlier study in dir, if any; writes nothing
  PairStudy(PairOptions o, std::filesystem::path dir, MPI_Comm comm);
  /// before anything is written: every gap's scene is valid, a saved state of an unfinished gap
  /// comes from the same scene, and the directory is writable (messages name the option_name)
  void check(const std::vector<double>& gaps, const std::string& option_name) const;
  /// runs the gaps in turn (progress on stderr, a summary line per gap on stdout); false when
  /// stopped by max_steps
  bool run(const std::vector<double>& gaps);

 private:
  bool run_gap(double W, long& steps);
  std::filesystem::path orbit_path(double W) const;
  std::filesystem::path scene_path(double W) const;
  std::filesystem::path state_path(double W) const;
  const std::string* row_of(double W) const;
  bool continues(double W) const;
  void write_table() const;
  PairOptions o_;
  std::filesystem::path dir_, table_;
  MPI_Comm comm_;
  int rank_ = 0;
  std::vector<std::string> done_;  // the table's rows of finished gaps
};

}  // namespace bics::studies
