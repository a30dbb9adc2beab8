// Parallel path: cells owned by ranks give the same geometry bit for bit on every rank.
#include <petscsys.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "bics/surface/shapes.hpp"
#include "bics/surface/surface.hpp"

using namespace bics;

TEST_CASE("Geometry is identical on every rank and sums over owned cells", "[parallel][surface]") {
  int rank = 0, size = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  const int p = 16;
  sh::ShTransform tr(p);
  const surface::Surface s(tr, surface::shapes::rbc_reference(p, 0.64));
  double v[3] = {s.area(), s.volume(), s.mean_curvature().abs().maxCoeff()};
  double vmin[3], vmax[3];
  MPI_Allreduce(v, vmin, 3, MPI_DOUBLE, MPI_MIN, PETSC_COMM_WORLD);
  MPI_Allreduce(v, vmax, 3, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  for (int k = 0; k < 3; ++k) CHECK(vmin[k] == vmax[k]);
  // eight spheres of radius 1 + c/10, owned round-robin: the total area does not depend on np
  double local = 0.0;
  for (int c = rank; c < 8; c += size) {
    const surface::Surface sc(tr, surface::shapes::sphere(p, 1.0 + 0.1 * c));
    local += sc.area();
  }
  double total = 0.0;
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  double exact = 0.0;
  for (int c = 0; c < 8; ++c) exact += 4 * std::numbers::pi * std::pow(1.0 + 0.1 * c, 2);
  CHECK(total == Approx(exact).epsilon(1e-13));
}
