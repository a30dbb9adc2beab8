// The membrane loads' grid (numerics.load_upsample): a degree-p shape's nonlinear load aliases on
// coarse evaluation grids, and the error falls fast as the grid is refined (docs/validation.md,
// "The numerics of the pair distance").
#include <catch2/catch.hpp>
#include <cmath>

#include "bics/membrane/membrane.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;
using namespace bics::membrane;
namespace shapes = surface::shapes;

TEST_CASE("Membrane loads: the aliasing of the evaluation grid falls fast from 2p to 4p", "[membrane]") {
  const int p = 6;
  const sh::ShVector ref = shapes::capsule_reference(p, 0.98);
  const sh::ShVector x = shapes::smoothly_deformed(ref, 0.15);
  const sh::ShTransform tp(p);
  auto load = [&](int upsample) {
    Membrane m(ref, upsample * p);
    m.add(std::make_unique<NeoHookeanLaw>(1.0));
    return tp.synthesize(m.load(x));
  };
  const sh::GridVector exact = load(8);
  auto error = [&](int upsample) {
    const sh::GridVector f = load(upsample);
    double e = 0, n = 0;
    for (int k = 0; k < 3; ++k) {
      e = std::max(e, (f[k] - exact[k]).abs().maxCoeff());
      n = std::max(n, exact[k].abs().maxCoeff());
    }
    return e / n;
  };
  const double e2 = error(2), e3 = error(3), e4 = error(4), e6 = error(6);
  INFO("load error against the grid of order 8p: 2p " << e2 << ", 3p " << e3 << ", 4p " << e4 << ", 6p " << e6);
  CHECK(e2 > 1e-4);  // the aliasing is there at 2p
  // measured 6.3e-4, 1.1e-5, 1.2e-7, 2.1e-11: faster than geometric in the grid's order
  CHECK(e3 < e2 / 20);
  CHECK(e4 < e3 / 20);
  CHECK(e6 < e4 / 1000);
}
