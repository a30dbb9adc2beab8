// Variational consistency of every law: dE[x; v] = -int f . v dA, the mismatch decaying
// spectrally in p (docs/theory.md section 4). Shapes: capsule (nu = 0.98) and RBC (nu = 0.64) under
// a smooth deformation, v a random smooth direction; load evaluated at q = 2p. Measured at the
// last p (docs/membrane.md): capsule ~1e-11 (the difference-quotient floor) from p = 16 on;
// RBC elastic 2.5e-9 (Skalak) to 1.4e-8 (neo-Hookean) at p = 32, bending and tension ~1e-10 at 24.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <sstream>

#include "bics/membrane/membrane.hpp"
#include "membrane/support.hpp"
#include "support/convergence.hpp"

using namespace bics;
using namespace bics::membrane;
namespace shapes = surface::shapes;

namespace {

// |dE + int f.v dA| / |dE| for the law made by make(), shape made by ref(p), deformation a.
double mismatch(int p, int q, const std::function<sh::ShVector(int)>& ref, double a,
                const std::function<std::unique_ptr<MembraneLaw>()>& make) {
  const sh::ShVector X = ref(p);
  const sh::ShVector x = test::smoothly_deformed(X, a);
  const sh::ShVector v = test::smooth_direction(p, 4, 17);
  Membrane mem(X, q);
  mem.add(make());
  const double e = 2e-4;  // 4th-order central difference: truncation ~e^4, round-off ~1e-16/e
  const double dE = (8.0 * (mem.energy(test::axpy(x, e, v)) - mem.energy(test::axpy(x, -e, v))) -
                     (mem.energy(test::axpy(x, 2 * e, v)) - mem.energy(test::axpy(x, -2 * e, v)))) /
                    (12.0 * e);
  const sh::ShTransform& tq = mem.evaluation_transform();
  const surface::Surface s(tq, x);
  const sh::GridVector f = mem.load_on_grid(x);
  const sh::GridVector vg = tq.synthesize(sh::resample(v, q));
  const double work = s.integrate(f[0] * vg[0] + f[1] * vg[1] + f[2] * vg[2]);
  return std::abs(dE + work) / std::abs(dE);
}

void check_spectral(const std::string& what, const std::function<sh::ShVector(int)>& ref, double a,
                    const std::function<std::unique_ptr<MembraneLaw>()>& make, int p0, int p1, double bound,
                    double slope) {
  std::vector<double> ps, errs;
  for (int p = p0; p <= p1; p += 4) {
    ps.push_back(p);
    errs.push_back(mismatch(p, 2 * p, ref, a, make));
  }
  std::ostringstream list;
  list.precision(2);
  for (double e : errs) list << " " << std::scientific << e;
  INFO(what << ": mismatch" << list.str());
  // the coarsest p is resolution-limited; then spectral decay down to the difference-quotient
  // floor (~1e-11: truncation e^4, round-off 1e-16/e), excluded from the fit at 1e-10
  CHECK(errs.front() > 1e-8);
  CHECK(errs.back() < bound);
  CHECK(bics::test::log10_slope(ps, errs, 1e-10) < slope);
}

auto capsule = [](int p) { return shapes::capsule_reference(p, 0.98); };  // from p = 4
auto rbc = [](int p) { return shapes::rbc_reference(p, 0.64); };

}  // namespace

TEST_CASE("Skalak load is the variational derivative of its energy", "[membrane]") {
  for (double C : {1.0, 10.0, 200.0}) {
    check_spectral(
        "capsule, Skalak C = " + std::to_string(C), capsule, 0.1, [C] { return std::make_unique<SkalakLaw>(1.0, C); },
        4, 24, 1e-9, -0.2);
    check_spectral(
        "rbc, Skalak C = " + std::to_string(C), rbc, 0.1, [C] { return std::make_unique<SkalakLaw>(1.0, C); }, 8, 32,
        1e-7, -0.2);
  }
}

TEST_CASE("Neo-Hookean load is the variational derivative of its energy", "[membrane]") {
  check_spectral(
      "capsule, NH", capsule, 0.1, [] { return std::make_unique<NeoHookeanLaw>(1.0); }, 4, 24, 1e-9, -0.2);
  check_spectral(
      "rbc, NH", rbc, 0.1, [] { return std::make_unique<NeoHookeanLaw>(1.0); }, 8, 32, 1e-7, -0.2);
}

TEST_CASE("Helfrich load is the variational derivative of its energy", "[membrane]") {
  for (double c0 : {0.0, 1.5}) {
    check_spectral(
        "capsule, bending c0 = " + std::to_string(c0), capsule, 0.1,
        [c0] { return std::make_unique<HelfrichLaw>(1.0, c0); }, 4, 24, 1e-9, -0.2);
    check_spectral(
        "rbc, bending c0 = " + std::to_string(c0), rbc, 0.1, [c0] { return std::make_unique<HelfrichLaw>(1.0, c0); }, 8,
        24, 1e-8, -0.2);
  }
}

TEST_CASE("Surface-tension load is the variational derivative of sigma A", "[membrane]") {
  check_spectral(
      "capsule, tension", capsule, 0.1, [] { return std::make_unique<SurfaceTensionLaw>(1.0); }, 4, 24, 1e-9, -0.2);
  check_spectral(
      "rbc, tension", rbc, 0.1, [] { return std::make_unique<SurfaceTensionLaw>(1.0); }, 8, 24, 1e-8, -0.2);
}
