// Time integrators on a linear test problem with a known solution: convergence orders of the fixed
// steps, error control and state restoration of the adaptive one.
#include <catch2/catch.hpp>
#include <cmath>

#include "bics/solver/model.hpp"
#include "bics/util/error.hpp"

using namespace bics;
using solver::Rhs;

namespace {
// dx/dt = -k x + i w x on every coefficient: x(t) = x0 exp((-k + i w) t)
Rhs linear(double k, double w, int* calls = nullptr) {
  return [=](double, const std::vector<sh::ShVector>& x) {
    if (calls) ++*calls;
    std::vector<sh::ShVector> u = x;
    for (auto& cell : u)
      for (auto& c : cell) c.c *= std::complex<double>(-k, w);
    return u;
  };
}
std::vector<sh::ShVector> initial() {
  sh::ShVector v{sh::ShCoeffs(2), sh::ShCoeffs(2), sh::ShCoeffs(2)};
  v[0](1, 0) = 1.0;
  v[1](2, 1) = {0.5, -0.25};
  v[2](0, 0) = 2.0;
  return {v};
}
double error_at(const std::vector<sh::ShVector>& x, double k, double w, double t) {
  const auto x0 = initial();
  const std::complex<double> g = std::exp(std::complex<double>(-k, w) * t);
  double e = 0;
  for (int c = 0; c < 3; ++c) e = std::max(e, (x[0][c].c - g * x0[0][c].c).cwiseAbs().maxCoeff());
  return e;
}
}  // namespace

TEST_CASE("Fixed-step Runge-Kutta: orders 2 and 4", "[solver]") {
  const double k = 1.0, w = 3.0, T = 1.0;
  for (auto [scheme, order] : {std::pair{solver::RkScheme::Heun2, 2}, {solver::RkScheme::Classic4, 4}}) {
    std::vector<double> errs;
    for (int n : {20, 40, 80}) {
      auto x = initial();
      for (int s = 0; s < n; ++s) solver::rk_step(scheme, linear(k, w), s * T / n, T / n, x);
      errs.push_back(error_at(x, k, w, T));
    }
    const double rate1 = std::log2(errs[0] / errs[1]), rate2 = std::log2(errs[1] / errs[2]);
    INFO("order " << order << ": rates " << rate1 << ", " << rate2);
    CHECK(std::abs(rate2 - order) < 0.15);
    CHECK(std::abs(rate1 - order) < 0.3);
  }
}

TEST_CASE("Adaptive RK23: meets its tolerance and leaves the state untouched on rejection", "[solver]") {
  // stiff decay started with a far too large step: the first attempts must be rejected
  const double k = 50.0, w = 2.0, T = 0.5;
  solver::AdaptiveOptions opt;
  opt.rtol = 1e-6;
  opt.atol = 1e-9;
  solver::AdaptiveRk23 rk(opt);
  auto x = initial();
  const auto before = x;
  const solver::StepReport r = rk.step(linear(k, w), 0.0, 1.0, x);
  CHECK_FALSE(r.accepted);
  for (int c = 0; c < 3; ++c) CHECK((x[0][c].c - before[0][c].c).norm() == 0.0);
  CHECK(r.dt_next < 1.0);
  rk.advance(linear(k, w), 0.0, T, r.dt_next, x);
  const double e = error_at(x, k, w, T);
  INFO("accepted " << rk.accepted() << ", rejected " << rk.rejected() << ", error " << e);
  CHECK(rk.rejected() >= 1);
  CHECK(e < 1e-6);
  // a tighter tolerance takes more steps and is more accurate
  solver::AdaptiveOptions tight = opt;
  tight.rtol = 1e-9;
  tight.atol = 1e-12;
  solver::AdaptiveRk23 rk2(tight);
  auto y = initial();
  rk2.advance(linear(k, w), 0.0, T, 1e-3, y);
  CHECK(rk2.accepted() > rk.accepted());
  CHECK(error_at(y, k, w, T) < 0.1 * e);
}

TEST_CASE("Adaptive RK23 rejects non-finite states and reports a step collapse", "[solver]") {
  Rhs blowup = [](double, const std::vector<sh::ShVector>& x) {
    std::vector<sh::ShVector> u = x;
    for (auto& cell : u)
      for (auto& c : cell) c.c.setConstant(std::numeric_limits<double>::quiet_NaN());
    return u;
  };
  solver::AdaptiveOptions opt;
  opt.dt_min = 1e-3;
  solver::AdaptiveRk23 rk(opt);
  auto x = initial();
  const solver::StepReport r = rk.step(blowup, 0.0, 0.1, x);
  CHECK_FALSE(r.accepted);
  CHECK(std::isfinite(std::abs(x[0][0].c[1])));
  CHECK_THROWS_WITH(rk.advance(blowup, 0.0, 1.0, 0.1, x), Catch::Contains("dt_min"));
}
