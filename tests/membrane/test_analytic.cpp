// Membrane laws against closed-form cases (docs/theory.md section 4, docs/theory.md section 10).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "bics/membrane/membrane.hpp"
#include "bics/membrane/shen2018.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"
#include "membrane/support.hpp"

using namespace bics;
using namespace bics::membrane;
namespace shapes = surface::shapes;
constexpr double pi = std::numbers::pi;

namespace {
double max_norm(const sh::GridVector& f) { return (f[0].square() + f[1].square() + f[2].square()).sqrt().maxCoeff(); }
}  // namespace

TEST_CASE("Isotropic inflation of a sphere: closed-form Skalak and neo-Hookean tensions", "[membrane]") {
  // Reference unit sphere inflated to radius s: lambda1 = lambda2 = s, isotropic Cauchy tension
  //   Skalak T = G_s (s^2 - 1 + C s^2 (s^4 - 1)),  neo-Hookean T = G_s (1 - s^-6),
  // load f = 2 T H n = -(2 T/s) n, energy 4 pi W(I1 = 2 s^2 - 2, I2 = s^4 - 1).
  const int p = 8;
  const double Gs = 1.3, C = 10.0;
  for (double s : {1.1, 0.9}) {
    const sh::ShVector X = shapes::sphere(p, 1.0), x = shapes::sphere(p, s);
    const double Tsk = Gs * (s * s - 1 + C * s * s * (std::pow(s, 4) - 1)), Tnh = Gs * (1 - std::pow(s, -6));
    for (int which = 0; which < 2; ++which) {
      Membrane mem(X, 2 * p);
      if (which == 0)
        mem.add(std::make_unique<SkalakLaw>(Gs, C));
      else
        mem.add(std::make_unique<NeoHookeanLaw>(Gs));
      const double T = which == 0 ? Tsk : Tnh;
      const surface::Surface cur(mem.evaluation_transform(), x);
      const sh::GridVector f = mem.load_on_grid(x);
      double err = 0;
      for (int c = 0; c < 3; ++c) err = std::max(err, (f[c] + 2 * T / s * cur.normal()[c]).abs().maxCoeff());
      INFO((which == 0 ? "Skalak" : "neo-Hookean") << ", s = " << s << ", T = " << T);
      CHECK(err < 1e-12 * std::abs(T));
      // the filtered load (order p) is exact too: the normal of a sphere is band-limited
      const sh::ShVector fc = mem.load(x);
      const sh::GridVector fg = mem.evaluation_transform().synthesize(sh::resample(fc, 2 * p));
      double errc = 0;
      for (int c = 0; c < 3; ++c) errc = std::max(errc, (fg[c] + 2 * T / s * cur.normal()[c]).abs().maxCoeff());
      CHECK(errc < 1e-12 * std::abs(T));
      const double I1 = 2 * s * s - 2, I2 = std::pow(s, 4) - 1;
      const double Wd =
          which == 0 ? Gs / 4 * (I1 * I1 + 2 * I1 - 2 * I2 + C * I2 * I2) : Gs / 2 * (I1 - 1 + 1 / (I2 + 1));
      CHECK(mem.energy(x) == Approx(4 * pi * Wd).epsilon(1e-13));
    }
  }
}

TEST_CASE("Elastic laws: zero load and zero energy at the reference shape", "[membrane]") {
  const int p = 16;
  for (const sh::ShVector& X : {shapes::capsule_reference(p, 0.98), shapes::rbc_reference(p, 0.64)}) {
    Membrane sk(X, 2 * p), nh(X, 2 * p);
    sk.add(std::make_unique<SkalakLaw>(1.0, 200.0));
    nh.add(std::make_unique<NeoHookeanLaw>(1.0));
    CHECK(max_norm(sk.load_on_grid(X)) < 1e-11);
    CHECK(max_norm(nh.load_on_grid(X)) < 1e-11);
    CHECK(std::abs(sk.energy(X)) < 1e-13);
    CHECK(std::abs(nh.energy(X)) < 1e-13);
  }
}

TEST_CASE("Bending: zero load on a sphere without, and with matching, spontaneous curvature", "[membrane]") {
  const int p = 12;
  for (double a : {1.0, 1.7}) {
    const sh::ShVector x = shapes::sphere(p, a);
    Membrane plain(x, 2 * p), matched(x, 2 * p);
    plain.add(std::make_unique<HelfrichLaw>(1.0));
    matched.add(std::make_unique<HelfrichLaw>(1.0, 2.0 / a));
    CHECK(max_norm(plain.load_on_grid(x)) < 1e-10);
    CHECK(max_norm(matched.load_on_grid(x)) < 1e-10);
    CHECK(plain.energy(x) == Approx(8 * pi).epsilon(1e-13));  // (kb/2) int (2/a)^2 dA = 8 pi kb
    CHECK(std::abs(matched.energy(x)) < 1e-12);
  }
}

TEST_CASE("Linearized Helfrich operator on a Y_lm perturbation of the unit sphere", "[membrane]") {
  // r = 1 + eps Y: normal load f_n = -kappa_b (l-1) l (l+1) (l+2) eps Y + O(eps^2); Y = Re(Y_lm).
  const int p = 12;
  const double kb = 0.7, eps = 1e-4;
  for (auto [l, m] : {std::pair{2, 0}, {3, 1}, {4, 2}, {6, 5}}) {
    sh::ShCoeffs y(p);
    y(l, m) = {m == 0 ? 1.0 : 0.5, 0.0};
    auto shape = [&](double e) {
      return shapes::from_function(p, [&](double t, double f) {
        const Eigen::Vector3d u(std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), std::cos(t));
        return Eigen::Vector3d((1.0 + e * sh::evaluate(y, t, f)) * u);
      });
    };
    Membrane mem(shapes::sphere(p), 2 * p);
    mem.add(std::make_unique<HelfrichLaw>(kb));
    const sh::ShTransform& tq = mem.evaluation_transform();
    auto normal_load = [&](double e) {
      const sh::ShVector x = shape(e);
      const surface::Surface s(tq, x);
      const sh::GridVector f = mem.load_on_grid(x);
      return sh::GridField(f[0] * s.normal()[0] + f[1] * s.normal()[1] + f[2] * s.normal()[2]);
    };
    const sh::GridField dfn = (normal_load(eps) - normal_load(-eps)) / (2 * eps);
    const sh::GridField exact = -kb * (l - 1.0) * l * (l + 1.0) * (l + 2.0) * tq.synthesize(sh::resample(y, 2 * p));
    INFO("l = " << l << ", m = " << m);
    CHECK((dfn - exact).abs().maxCoeff() < 1e-6 * exact.abs().maxCoeff());
  }
}

TEST_CASE("Laplace's law for a drop: load 2 sigma H n", "[membrane]") {
  const int p = 10;
  const double sigma = 0.4, a = 1.3;
  const sh::ShVector x = shapes::sphere(p, a);
  Membrane mem(x, 2 * p);
  mem.add(std::make_unique<SurfaceTensionLaw>(sigma));
  const surface::Surface s(mem.evaluation_transform(), x);
  const sh::GridVector f = mem.load_on_grid(x);
  for (int c = 0; c < 3; ++c) CHECK((f[c] + 2 * sigma / a * s.normal()[c]).abs().maxCoeff() < 1e-13);
  CHECK(mem.energy(x) == Approx(sigma * 4 * pi * a * a).epsilon(1e-14));
}

TEST_CASE("Laws combine by addition, and a law that is not configured is not evaluated", "[membrane]") {
  const int p = 12;
  const sh::ShVector X = shapes::capsule_reference(p, 0.98), x = test::smoothly_deformed(X, 0.05);
  Membrane both(X, 2 * p), sk(X, 2 * p), hb(X, 2 * p), none(X, 2 * p);
  both.add(std::make_unique<SkalakLaw>(1.0, 10.0));
  both.add(std::make_unique<HelfrichLaw>(0.1));
  sk.add(std::make_unique<SkalakLaw>(1.0, 10.0));
  hb.add(std::make_unique<HelfrichLaw>(0.1));
  const sh::GridVector fb = both.load_on_grid(x), fs = sk.load_on_grid(x), fh = hb.load_on_grid(x);
  for (int c = 0; c < 3; ++c) CHECK((fb[c] - fs[c] - fh[c]).abs().maxCoeff() < 1e-12);
  CHECK(both.energy(x) == Approx(sk.energy(x) + hb.energy(x)).epsilon(1e-14));

  // event counts (the test main turns PETSc logging on)
  const int bend0 = log::count("MembraneBending"), skal0 = log::count("MembraneSkalak");
  const int geo0 = log::count("MembraneGeometry");
  sk.load(x);
  CHECK(log::count("MembraneSkalak") == skal0 + 1);
  CHECK(log::count("MembraneBending") == bend0);
  const sh::ShVector zero = none.load(x);
  CHECK(log::count("MembraneGeometry") == geo0 + 1);  // only sk's evaluation computed geometry
  CHECK(zero[0].l2_norm() + zero[1].l2_norm() + zero[2].l2_norm() == 0.0);
  CHECK(none.energy(x) == 0.0);
}

TEST_CASE("The paper's parameters map onto Skalak explicitly: G_s = kappa_s/3, C = kappa_alpha/kappa_s", "[membrane]") {
  const Shen2018Membrane paper{2.4, 200.0, 0.0};
  const SkalakModuli m = from_shen2018(paper);
  CHECK(m.Gs == Approx(0.8));
  CHECK(m.C == 200.0);
  const SkalakLaw law(m.Gs, m.C);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> U(-0.3, 0.5);
  for (int k = 0; k < 20; ++k) {
    const double I1 = U(gen), I2 = U(gen);
    const double krueger = paper.kappa_s * (I1 * I1 + 2 * I1 - 2 * I2) / 12 +
                           paper.kappa_alpha_over_kappa_s * paper.kappa_s * I2 * I2 / 12;
    CHECK(law.W(I1, I2) == Approx(krueger).epsilon(1e-14));
  }
  CHECK(capillary_from_shen2018(0.05) == Approx(0.15));
  const std::string text = describe_shen2018_conversion(paper, 0.05);
  CHECK_THAT(text, Catch::Contains("G_s = kappa_s/3 = 0.8") && Catch::Contains("C = kappa_alpha/kappa_s = 200") &&
                       Catch::Contains("Ca = mu gamma_dot R/G_s = 0.15"));
}

TEST_CASE("Membrane laws refuse bad moduli with a message", "[membrane]") {
  CHECK_THROWS_WITH(SkalakLaw(0.0, 1.0), Catch::Contains("G_s must be positive"));
  CHECK_THROWS_WITH(SkalakLaw(1.0, -0.7), Catch::Contains("C must exceed"));
  CHECK_THROWS_AS(NeoHookeanLaw(-1.0), bics::Error);
  CHECK_THROWS_WITH(HelfrichLaw(0.0), Catch::Contains("kappa_b must be positive"));
  CHECK_THROWS_AS(SurfaceTensionLaw(0.0), bics::Error);
  CHECK_THROWS_WITH(Membrane(shapes::sphere(8), 6), Catch::Contains("at least the shape's order"));
}
