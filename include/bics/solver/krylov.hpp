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

/// GMRES on a MatShell of nloc local rows, its Mat, KSP and vectors created once and released by
/// RAII (also when a solve throws); solve() may be called any number of times with new operators
/// and right-hand sides of that size. The KSP gets the options prefix (-PREFIXksp_monitor,
/// -PREFIXksp_rtol, ... work: KSPSetFromOptions at creation).
class GmresSolver {
 public:
  /// preconditioned: every solve() gives an approximate inverse of A, applied on the right (the
  /// residual GMRES judges convergence by stays the true one, so the tolerance means the same).
  /// rtol and max_it are the defaults that the PETSc options (-PREFIXksp_rtol, ...) may override.
  GmresSolver(MPI_Comm comm, const std::string& prefix, PetscInt nloc, bool preconditioned, double rtol, int max_it);
  ~GmresSolver();
  GmresSolver(const GmresSolver&) = delete;
  GmresSolver& operator=(const GmresSolver&) = delete;

  PetscInt local_size() const { return nloc_; }
  bool preconditioned() const { return preconditioned_; }
  /// Solves A x = b, A acting through apply(in, out) on this rank's entries; x holds the initial
  /// guess and receives the solution. precondition: required when preconditioned, else unused.
  KrylovResult solve(const LinearMap& apply, const std::vector<double>& b, std::vector<double>& x,
                     const LinearMap* precondition = nullptr);

 private:
  void release();
  PetscInt nloc_;
  bool preconditioned_;
  LinearMap op_, pm_;  // the MatShell's and the PCShell's contexts point here
  Mat A_ = nullptr;
  Vec b_ = nullptr, x_ = nullptr;
  KSP ksp_ = nullptr;
};

/// One solve with a GmresSolver made for it (tests, one-off solves).
KrylovResult gmres_solve(MPI_Comm comm, const char* prefix, PetscInt nloc, const LinearMap& apply,
                         const std::vector<double>& b, std::vector<double>& x, double rtol, int max_it,
                         const LinearMap* precondition = nullptr);

}  // namespace bics::solver
