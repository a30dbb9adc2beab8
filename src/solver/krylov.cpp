#include "bics/solver/krylov.hpp"

#include "bics/util/error.hpp"

namespace bics::solver {

namespace {
// out = m(in) on the vectors' local arrays: the MatShell's product and the PCShell's application
PetscErrorCode call(const LinearMap& m, Vec in, Vec out) {
  PetscFunctionBeginUser;
  const PetscScalar* a = nullptr;
  PetscScalar* b = nullptr;
  PetscCall(VecGetArrayRead(in, &a));
  PetscCall(VecGetArray(out, &b));
  m(a, b);
  PetscCall(VecRestoreArray(out, &b));
  PetscCall(VecRestoreArrayRead(in, &a));
  PetscFunctionReturn(0);
}

PetscErrorCode shell_mult(Mat A, Vec in, Vec out) {
  PetscFunctionBeginUser;
  LinearMap* m = nullptr;
  PetscCall(MatShellGetContext(A, &m));
  PetscCall(call(*m, in, out));
  PetscFunctionReturn(0);
}

PetscErrorCode shell_pc(PC pc, Vec in, Vec out) {
  PetscFunctionBeginUser;
  LinearMap* m = nullptr;
  PetscCall(PCShellGetContext(pc, &m));
  PetscCall(call(*m, in, out));
  PetscFunctionReturn(0);
}

void check(PetscErrorCode e) {
  if (e) throw Error("PETSc failed in a GMRES solve (error code " + std::to_string(e) + ")");
}
}  // namespace

GmresSolver::GmresSolver(MPI_Comm comm, const std::string& prefix, PetscInt nloc, bool preconditioned, double rtol,
                         int max_it)
    : nloc_(nloc), preconditioned_(preconditioned) {
  try {
    check(MatCreateShell(comm, nloc, nloc, PETSC_DETERMINE, PETSC_DETERMINE, &op_, &A_));
    check(MatShellSetOperation(A_, MATOP_MULT, (void (*)(void))shell_mult));
    check(MatCreateVecs(A_, &x_, &b_));
    check(KSPCreate(comm, &ksp_));
    check(KSPSetOptionsPrefix(ksp_, prefix.c_str()));
    check(KSPSetType(ksp_, KSPGMRES));
    check(KSPSetOperators(ksp_, A_, A_));
    PC pc;
    check(KSPGetPC(ksp_, &pc));
    if (preconditioned) {
      check(PCSetType(pc, PCSHELL));
      check(PCShellSetContext(pc, &pm_));
      check(PCShellSetApply(pc, shell_pc));
      check(PCShellSetName(pc, "bics block"));
      check(KSPSetPCSide(ksp_, PC_RIGHT));
    } else {
      check(PCSetType(pc, PCNONE));
    }
    check(KSPSetTolerances(ksp_, rtol, PETSC_DEFAULT, PETSC_DEFAULT, max_it));
    check(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE));
    check(KSPSetFromOptions(ksp_));
  } catch (...) {
    release();
    throw;
  }
}

GmresSolver::~GmresSolver() { release(); }

void GmresSolver::release() {
  if (ksp_) KSPDestroy(&ksp_);
  if (b_) VecDestroy(&b_);
  if (x_) VecDestroy(&x_);
  if (A_) MatDestroy(&A_);
}

KrylovResult GmresSolver::solve(const LinearMap& apply, const std::vector<double>& b, std::vector<double>& x,
                                const LinearMap* precondition) {
  require(b.size() == std::size_t(nloc_) && x.size() == std::size_t(nloc_),
          "GMRES: the vectors must have the solver's size");
  require(!preconditioned_ || precondition, "GMRES: a preconditioned solver needs its preconditioner");
  op_ = apply;
  pm_ = preconditioned_ ? *precondition : LinearMap();
  PetscScalar* p = nullptr;
  check(VecGetArray(b_, &p));
  std::copy(b.begin(), b.end(), p);
  check(VecRestoreArray(b_, &p));
  check(VecGetArray(x_, &p));
  std::copy(x.begin(), x.end(), p);
  check(VecRestoreArray(x_, &p));
  check(KSPSolve(ksp_, b_, x_));
  KSPConvergedReason reason;
  PetscInt its = 0;
  check(KSPGetConvergedReason(ksp_, &reason));
  check(KSPGetIterationNumber(ksp_, &its));
  const PetscScalar* r = nullptr;
  check(VecGetArrayRead(x_, &r));
  std::copy(r, r + x.size(), x.begin());
  check(VecRestoreArrayRead(x_, &r));
  return {int(its), reason > 0, KSPConvergedReasons[reason]};
}

KrylovResult gmres_solve(MPI_Comm comm, const char* prefix, PetscInt nloc, const LinearMap& apply,
                         const std::vector<double>& b, std::vector<double>& x, double rtol, int max_it,
                         const LinearMap* precondition) {
  GmresSolver s(comm, prefix, nloc, precondition != nullptr, rtol, max_it);
  return s.solve(apply, b, x, precondition);
}

}  // namespace bics::solver
