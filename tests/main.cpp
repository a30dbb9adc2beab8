// Test main: PETSc (and MPI) around Catch2, so tests of parallel paths can run at any np.
// Tests tagged [parallel] are run by ctest at np = 1 and np = 2.
#define CATCH_CONFIG_RUNNER
#include <petscsys.h>
#include <catch2/catch.hpp>

int main(int argc, char** argv) {
  // PETSc must not see Catch's arguments: initialize with argv[0] only.
  int pargc = 1;
  char** pargv = argv;
  if (PetscInitialize(&pargc, &pargv, nullptr, nullptr) != 0) return 1;
  PetscLogDefaultBegin();  // event counts: tests check that inactive terms are never evaluated
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  Catch::Session session;
  int rc = session.applyCommandLine(argc, argv);
  if (rc == 0) rc = session.run();
  int global = 0;
  MPI_Allreduce(&rc, &global, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD);
  PetscFinalize();
  return global;
}
