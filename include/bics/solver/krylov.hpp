#pragma once
// Matrix-free GMRES on a PETSc MatShell, shared by the velocity solve and the semi-implicit step.
#include <petscksp.h>

#include <functional>
#include <string>
#include <vector>

namespace bics::solver {

struct KrylovResult {
  int iterations = 0;
  bool converged = false;
  std::string reason;
};

/// Solves A x = b with GMRES (no preconditioner). A acts through apply(in, out) on this rank's nloc
/// entries; x holds the initial guess and receives the solution. The KSP gets the options prefix
/// (so -PREFIXksp_monitor, -PREFIXksp_rtol, ... work) and KSPSetFromOptions.
KrylovResult gmres_solve(MPI_Comm comm, const char* prefix, PetscInt nloc,
                         const std::function<void(const double* in, double* out)>& apply, const std::vector<double>& b,
                         std::vector<double>& x, double rtol, int max_it);

}  // namespace bics::solver
