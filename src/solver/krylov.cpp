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

KrylovResult gmres_solve(MPI_Comm comm, const char* prefix, PetscInt nloc, const LinearMap& apply,
                         const std::vector<double>& b, std::vector<double>& x, double rtol, int max_it,
                         const LinearMap* precondition) {
  LinearMap op = apply;
  LinearMap pm = precondition ? *precondition : LinearMap();
  Mat A;
  Vec bv, xv;
  KSP ksp;
  check(MatCreateShell(comm, nloc, nloc, PETSC_DETERMINE, PETSC_DETERMINE, &op, &A));
  check(MatShellSetOperation(A, MATOP_MULT, (void (*)(void))shell_mult));
  check(MatCreateVecs(A, &xv, &bv));
  PetscScalar* p = nullptr;
  check(VecGetArray(bv, &p));
  std::copy(b.begin(), b.end(), p);
  check(VecRestoreArray(bv, &p));
  check(VecGetArray(xv, &p));
  std::copy(x.begin(), x.end(), p);
  check(VecRestoreArray(xv, &p));
  check(KSPCreate(comm, &ksp));
  check(KSPSetOptionsPrefix(ksp, prefix));
  check(KSPSetType(ksp, KSPGMRES));
  check(KSPSetOperators(ksp, A, A));
  PC pc;
  check(KSPGetPC(ksp, &pc));
  if (precondition) {
    check(PCSetType(pc, PCSHELL));
    check(PCShellSetContext(pc, &pm));
    check(PCShellSetApply(pc, shell_pc));
    check(PCShellSetName(pc, "bics block"));
    check(KSPSetPCSide(ksp, PC_RIGHT));
  } else {
    check(PCSetType(pc, PCNONE));
  }
  check(KSPSetTolerances(ksp, rtol, PETSC_DEFAULT, PETSC_DEFAULT, max_it));
  check(KSPSetInitialGuessNonzero(ksp, PETSC_TRUE));
  check(KSPSetFromOptions(ksp));
  check(KSPSolve(ksp, bv, xv));
  KSPConvergedReason reason;
  PetscInt its = 0;
  check(KSPGetConvergedReason(ksp, &reason));
  check(KSPGetIterationNumber(ksp, &its));
  const PetscScalar* r = nullptr;
  check(VecGetArrayRead(xv, &r));
  std::copy(r, r + x.size(), x.begin());
  check(VecRestoreArrayRead(xv, &r));
  KSPDestroy(&ksp);
  VecDestroy(&bv);
  VecDestroy(&xv);
  MatDestroy(&A);
  return {int(its), reason > 0, KSPConvergedReasons[reason]};
}

}  // namespace bics::solver
