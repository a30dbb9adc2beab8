#pragma once
// Small MPI helpers.
#include <mpi.h>

#include <vector>

namespace bics::mpi {

/// Concatenates every rank's array of doubles, in rank order, on every rank.
std::vector<double> allgather(const double* data, int n, MPI_Comm comm);
inline std::vector<double> allgather(const std::vector<double>& v, MPI_Comm comm) {
  return allgather(v.data(), int(v.size()), comm);
}
/// The same for ints (ids, counts).
std::vector<int> allgather(const int* data, int n, MPI_Comm comm);
inline std::vector<int> allgather(const std::vector<int>& v, MPI_Comm comm) {
  return allgather(v.data(), int(v.size()), comm);
}

}  // namespace bics::mpi
