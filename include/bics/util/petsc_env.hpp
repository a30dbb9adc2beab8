#pragma once
// RAII owner of PetscInitialize/PetscFinalize (and so of MPI) for one process.
#include <petscsys.h>

namespace bics {

class PetscEnvironment {
 public:
  /// Initializes PETSc (and MPI). help is shown by -help.
  PetscEnvironment(int* argc, char*** argv, const char* help);
  ~PetscEnvironment();
  PetscEnvironment(const PetscEnvironment&) = delete;
  PetscEnvironment& operator=(const PetscEnvironment&) = delete;

  /// PETSc's own error code of the initialization (0 on success).
  PetscErrorCode status() const { return status_; }
  int rank() const;
  int size() const;

 private:
  PetscErrorCode status_ = 0;
};

}  // namespace bics
