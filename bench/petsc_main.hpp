#pragma once
// The main() of the benchmark programs: Google Benchmark inside PETSc (and MPI).
#include <benchmark/benchmark.h>
#include <petscsys.h>

inline int run_benchmarks(int argc, char** argv) {
  int pargc = 1;
  PetscInitialize(&pargc, &argv, nullptr, nullptr);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  PetscFinalize();
  return 0;
}
