#pragma once
// Checkpoints: everything a run needs to continue exactly where it was (HDF5, one file per
// checkpoint, written by rank 0). The state is the cells' SH coefficients, so a checkpoint taken at
// any number of ranks restarts at any other.
#include <mpi.h>

#include <string>
#include <utility>
#include <vector>

#include "bics/sh/coeffs.hpp"

namespace bics::solver {
class Simulation;
}

namespace bics::io {

/// Format 2 (written now) adds the run's definition and a checksum; format 1 files (no "format"
/// attribute) are still read, without either.
constexpr int kCheckpointFormat = 2;

struct Checkpoint {
  double time = 0, dt = 0;
  int step = 0;
  std::vector<sh::ShVector> shapes;
  std::vector<double> initial_volumes, initial_areas;
  double wall_seconds = 0;  // the run's wall time up to here (0 in checkpoints written before it was kept)
  /// What defines the run (scene::definition): compared on --resume and --from. Empty in format 1.
  std::vector<std::pair<std::string, std::string>> definition;
  int format = kCheckpointFormat;  // as read (1: an earlier bics's file)
};

/// Writes atomically (a temporary file, flushed, then renamed into place): a run killed at any
/// moment leaves either the old file or the whole new one.
void write_checkpoint(const std::string& path, const Checkpoint& c);
/// Reads and verifies (format version, every dataset present with its size, the checksum, finite
/// values); a damaged file is a bics::Error that names the file and what is wrong with it.
Checkpoint read_checkpoint(const std::string& path);

/// The definitions' differences as messages "key: the checkpoint has A, the scene B" (keys only
/// in one of them too), skipping keys for which skip(key) is true.
std::vector<std::string> definition_changes(const std::vector<std::pair<std::string, std::string>>& checkpoint,
                                            const std::vector<std::pair<std::string, std::string>>& scene,
                                            bool (*skip)(const std::string&) = nullptr);

/// Every rank's cells (SH coefficients of order p), in rank order, gathered on every rank.
std::vector<sh::ShVector> gather_shapes(const std::vector<sh::ShVector>& local, int p, MPI_Comm comm);

/// A run's whole state (every rank's cells, their initial volumes and areas), gathered on every
/// rank: what write_checkpoint takes. Collective.
Checkpoint snapshot(const solver::Simulation& sim, int p, MPI_Comm comm, double wall_seconds);

/// The inverse of snapshot on one rank: restores this rank's cells [first, first + count) of c into
/// sim, at the checkpoint's time and step count and with step dt. With p >= 0 the shapes are
/// resampled to order p (a checkpoint of another resolution); with p < 0 they are taken as they are
/// (Simulation::restore refuses another order then).
void restore(solver::Simulation& sim, const Checkpoint& c, int first, int count, double dt, int p = -1);

}  // namespace bics::io
