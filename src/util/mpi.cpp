#include "bics/util/mpi.hpp"

namespace bics::mpi {

namespace {
template <class T>
std::vector<T> allgather_as(const T* data, int n, MPI_Datatype type, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  std::vector<int> counts(size), displs(size, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < size; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  std::vector<T> all(displs.back() + counts.back());
  MPI_Allgatherv(data, n, type, all.data(), counts.data(), displs.data(), type, comm);
  return all;
}
}  // namespace

std::vector<double> allgather(const double* data, int n, MPI_Comm comm) {
  return allgather_as(data, n, MPI_DOUBLE, comm);
}
std::vector<int> allgather(const int* data, int n, MPI_Comm comm) { return allgather_as(data, n, MPI_INT, comm); }

}  // namespace bics::mpi
