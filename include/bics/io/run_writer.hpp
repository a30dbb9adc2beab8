#pragma once
// The outputs of `bics run` in its directory (docs/user-guide.md, "Outputs"): diagnostics.csv (a
// row per output time, in the scene's output units), checkpoints (the newest output.checkpoints_kept
// kept), the surfaces (run.h5 + run.xmf) and summary.json (written whole at the end: its presence
// marks a finished run); and what a resumed run reads back of them.
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bics/scene/scene.hpp"

namespace bics::sh {
class ShTransform;
}
namespace bics::solver {
class CellModel;
class Simulation;
}  // namespace bics::solver

namespace bics::io {

class SurfaceWriter;

/// checkpoint-*.h5 in dir, oldest first
std::vector<std::filesystem::path> list_checkpoints(const std::filesystem::path& dir);
/// the header of the scene's diagnostics.csv
std::string diagnostics_header(const scene::Scene& s);
/// The number of lines of diagnostics.csv (its header and rows) up to time t (the checkpoint a run
/// resumes from, in the scene's output time unit): the header must be the scene's and every row
/// whole, else a bics::Error names the line. Only the last line may be cut short (a run killed
/// while writing it, after its last checkpoint); it is dropped. Read line by line, in constant
/// memory.
std::size_t diagnostics_rows_until(const std::filesystem::path& csv, double t, const scene::Scene& s);
/// the scene's output unit of time (1, or 1/shear_rate in s with [output] units = "physical")
double output_time_unit(const scene::Scene& s);

/// The output times k * every, k = 1, 2, ... after a given time, by their index k: a sum of every's
/// drifts from the steps' times over a long run (after 3900 outputs of every 0.1 at steps of 0.02
/// it missed the step at t = 389.5 by more than the comparison's 2e-11 and took every later row one
/// step late), and a resumed run would restart the sum elsewhere; k * every is the same in both.
class OutputTimes {
 public:
  /// the first time after t (a time within 1e-9 every of a multiple counts as that multiple)
  OutputTimes(double every, double t) : every_(every), k_(static_cast<long long>(std::floor(t / every + 1e-9)) + 1) {}
  double next() const { return double(k_) * every_; }
  /// whether the time t, reached by a step dt, is at or past the next output time
  bool due(double t, double dt) const { return t >= next() - 1e-9 * dt; }
  void advance() { ++k_; }

 private:
  double every_;
  long long k_;
};

/// One cell's diagnostics at an output time (reduced units)
struct CellRow {
  double x, y, z, D, angle, dV, dA, Sxx, Sxz;
};

class RunWriter {
 public:
  /// definition: scene::definition(s), kept in every checkpoint
  RunWriter(const scene::Scene& s, std::vector<std::pair<std::string, std::string>> definition,
            std::filesystem::path dir, const solver::Simulation& sim, const solver::CellModel& model, MPI_Comm comm);
  ~RunWriter();
  /// Makes the directory; with overwrite removes an earlier run's outputs (old_checkpoints among
  /// them); writes diagnostics.csv anew, whole (the header, or on resume its first kept_lines
  /// lines, through a temporary file); opens the surfaces' file (continued on resume).
  void open(bool overwrite, bool resume, std::size_t kept_lines,
            const std::vector<std::filesystem::path>& old_checkpoints);
  /// every cell's diagnostics now, on every rank in scene order; with_stress false: without the
  /// stresslets (the membrane loads), as the rows taken before a step need only positions
  std::vector<CellRow> rows(bool with_stress = true) const;
  /// a row of diagnostics.csv: velocities from the positions before the last step (dt_last)
  void write_row(const std::vector<CellRow>& now, const std::vector<CellRow>& before, double dt_last);
  void write_surfaces();
  /// checkpoint-<steps>.h5, the oldest beyond output.checkpoints_kept removed
  void write_checkpoint(double wall_seconds);
  /// summary.json: how the run was started (scene file, --from and its allowed changes), the
  /// resolved scene and its units, the final cells and the time per stage
  void write_summary(const std::string& scene_path, const std::string& from, const std::vector<std::string>& changed,
                     double wall_seconds);
  /// GMRES iterations of the last step: the velocity solve's, or the semi-implicit step's
  int gmres_iterations() const;

 private:
  const scene::Scene& s_;
  std::vector<std::pair<std::string, std::string>> definition_;
  std::filesystem::path dir_;
  const solver::Simulation& sim_;
  const solver::CellModel& model_;
  MPI_Comm comm_;
  int rank_ = 0;
  bool stresslets_;
  struct Csv;
  std::unique_ptr<Csv> csv_;
  std::unique_ptr<sh::ShTransform> tp_;
  std::unique_ptr<SurfaceWriter> surfaces_;
};

}  // namespace bics::io
