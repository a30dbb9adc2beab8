#pragma once
// Checkpoints: everything a run needs to continue exactly where it was (HDF5, one file per
// checkpoint, written by rank 0). The state is the cells' SH coefficients, so a checkpoint taken at
// any number of ranks restarts at any other.
#include <mpi.h>

#include <string>
#include <vector>

#include "bics/sh/coeffs.hpp"

namespace bics::solver {
class Simulation;
}

namespace bics::io {

struct Checkpoint {
  double time = 0, dt = 0;
  int step = 0;
  std::vector<sh::ShVector> shapes;
  std::vector<double> initial_volumes, initial_areas;
  double wall_seconds = 0;  // the run's wall time up to here (0 in checkpoints written before it was kept)
};

/// Writes atomically (a temporary file renamed into place).
void write_checkpoint(const std::string& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::string& path);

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
