#pragma once
// From a validated scene to the objects of a run: the kernel of its domain, the velocity solver,
// the cells (membrane laws, bodies) owned by this rank, and the stepper options.
#include <memory>
#include <vector>

#include "bics/kernels/kernel.hpp"
#include "bics/scene/scene.hpp"
#include "bics/solver/simulation.hpp"

namespace bics::scene {

struct RunModel {
  std::unique_ptr<kernels::Kernel> kernel;
  std::unique_ptr<solver::VelocitySolver> solver;
  std::unique_ptr<solver::VelocitySolver> linear;  // semi-implicit: the same solver without imposed flow
  std::unique_ptr<solver::CellModel> model;
  std::vector<sh::ShVector> initial;  // this rank's cells, initial shapes
  int first = 0;                      // global index of this rank's first cell (contiguous blocks)
};

/// Cells are distributed in contiguous blocks over the ranks of comm, in scene order.
RunModel build(const Scene& s, MPI_Comm comm);
solver::SimulationOptions simulation_options(const Scene& s);

}  // namespace bics::scene
