// The velocity's interaction terms (src/solver/terms.hpp): each domain builds its own list.
#include <catch2/catch.hpp>

#include "../../src/solver/terms.hpp"
#include "bics/kernels/blake.hpp"
#include "bics/kernels/two_wall.hpp"

using namespace bics;
using solver::detail::grid_bit;

namespace {
std::vector<std::string> names(const kernels::Kernel& k, const solver::Discretization& d) {
  std::vector<std::string> out;
  for (const auto& t : solver::detail::make_terms(k, d)) out.push_back(t->name());
  return out;
}
unsigned grids(const kernels::Kernel& k, const solver::Discretization& d) {
  return solver::detail::grids_needed(solver::detail::make_terms(k, d));
}
}  // namespace

TEST_CASE("Each domain builds its own list of interaction terms", "[terms]") {
  solver::Discretization d;
  const kernels::FreeSpaceKernel free;
  const kernels::BlakeKernel wall(-2.0, 1);
  const kernels::TwoWallKernel walls(3.0);  // the exact evaluator: no table to build
  using V = std::vector<std::string>;
  CHECK(names(free, d) ==
        V{"self, singular", "other cells, far field (free space)", "other cells, near-singular correction"});
  CHECK(grids(free, d) == grid_bit(solver::detail::kUpsampled));
  // one wall: the whole kernel for other cells, its regular remainder on the own cell
  const V one = names(wall, d);
  REQUIRE(one.size() == 4);
  CHECK(one[1] == "other cells, far field (" + wall.name() + ")");
  CHECK(one[3] == "self, regular remainder");
  // two walls: the free-space far field, and the walls' images and smooth part on their own grids
  CHECK(names(walls, d) == V{"self, singular", "other cells, far field (free space)",
                             "other cells, near-singular correction", "walls, Blake images", "walls, smooth part"});
  CHECK(grids(walls, d) ==
        (grid_bit(solver::detail::kUpsampled) | grid_bit(solver::detail::kImage) | grid_bit(solver::detail::kOrderP)));
  // without near-singular evaluation the correction is not in the list
  d.near_singular = false;
  CHECK(names(free, d) == V{"self, singular", "other cells, far field (free space)"});
}
