#include "bics/util/petsc_env.hpp"

namespace bics {

PetscEnvironment::PetscEnvironment(int* argc, char*** argv, const char* help) {
  status_ = PetscInitialize(argc, argv, nullptr, help);
}

PetscEnvironment::~PetscEnvironment() {
  if (status_ == 0) PetscFinalize();
}

int PetscEnvironment::rank() const {
  int r = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &r);
  return r;
}

int PetscEnvironment::size() const {
  int s = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &s);
  return s;
}

}  // namespace bics
