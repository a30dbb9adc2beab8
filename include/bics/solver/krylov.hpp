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

using LinearMap = std::function<void(const double* in, double* out)>;

/// Solves A x = b with GMRES. A acts through apply(in, out) on this rank's nloc entries; x holds
/// the initial guess and receives the solution. precondition (optional) applies an approximate
/// inverse of A, on the right (the residual GMRES judges convergence by stays the true one, so
/// the tolerance means the same with and without it). The KSP gets the options prefix (so
/// -PREFIXksp_monitor, -PREFIXksp_rtol, ... work) and KSPSetFromOptions.
KrylovResult gmres_solve(MPI_Comm comm, const char* prefix, PetscInt nloc, const LinearMap& apply,
                         const std::vector<double>& b, std::vector<double>& x, double rtol, int max_it,
                         const LinearMap* precondition = nullptr);

}  // namespace bics::solver
