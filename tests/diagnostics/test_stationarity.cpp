// bics pair's window rules (--rule range, --rule mean) on orbits whose answer is known in closed
// form: an exponential approach (when each bound is first met), and a limit cycle (the range never
// settles, the means do, at the cycle's centre); its fit rule's condition on dX on shipped orbits.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "bics/diagnostics/stationarity.hpp"

using bics::diagnostics::judge;
using bics::diagnostics::OrbitPoint;
using bics::diagnostics::WindowRule;

namespace {
// the first time (orbit sampled every 0.1) at which the rule calls the orbit stationary; -1: never
template <class F>
double first_stationary(const WindowRule& rule, F&& point, double t_end) {
  std::vector<OrbitPoint> orbit;
  for (int i = 0; 0.1 * i <= t_end + 1e-9; ++i) {
    orbit.push_back(point(0.1 * i));
    const auto v = judge(rule, orbit);
    REQUIRE(v.judged == (orbit.back().t >= 2 * rule.window));
    if (v.stationary) return orbit.back().t;
  }
  return -1.0;
}
}  // namespace

TEST_CASE("range rule: an exponential approach is stationary once both spreads meet their bounds", "[diagnostics]") {
  // dZ = 5.6 - 0.5 exp(-t/10), dX = 0.05 exp(-t/20); window 5, tol 1e-3 (bound 5e-3). dZ's
  // spread over the last window is 0.5 (e^0.5 - 1) e^(-t/10) < 5e-3 from t = 41.73 on, dX's
  // 0.05 (e^0.25 - 1) e^(-t/20) < 5e-3 from t = 20.9 on
  auto orbit = [](double t) { return OrbitPoint{t, 0.05 * std::exp(-t / 20), 5.6 - 0.5 * std::exp(-t / 10)}; };
  WindowRule absolute{WindowRule::Kind::range, 5.0, 1e-3, 0.0};
  const double t_abs = first_stationary(absolute, orbit, 200);
  const double z_bound = 10 * std::log(0.5 * (std::exp(0.5) - 1) / 5e-3);
  CHECK(t_abs > z_bound);
  CHECK(t_abs < z_bound + 0.1 + 1e-9);
  // with dx_rel = 0.05, dX's spread (5.7 times 0.05 |dX|) must fall below the floor 1 % of the
  // bound, 5e-5: from t = 20 ln(0.05 (e^0.25 - 1)/5e-5) = 112.9 on. A slowly migrating pair is
  // not taken for a fixed point.
  WindowRule relative{WindowRule::Kind::range, 5.0, 1e-3, 0.05};
  const double t_rel = first_stationary(relative, orbit, 200);
  const double x_floor = 20 * std::log(0.05 * (std::exp(0.25) - 1) / 5e-5);
  CHECK(t_rel > x_floor);
  CHECK(t_rel < x_floor + 0.1 + 1e-9);
}

TEST_CASE("mean rule: a limit cycle's means settle at its centre, its range never does", "[diagnostics]") {
  // period 3, windows of 15 (five periods): the means of two successive windows agree
  auto orbit = [](double t) {
    const double s = std::sin(2 * M_PI * t / 3);
    return OrbitPoint{t, 0.01 + 0.002 * s, 5.6 + 0.2 * s};
  };
  WindowRule range{WindowRule::Kind::range, 15.0, 1e-3, 0.05};
  CHECK(first_stationary(range, orbit, 150) < 0);
  WindowRule mean{WindowRule::Kind::mean, 15.0, 1e-3, 0.05};
  const double t = first_stationary(mean, orbit, 150);
  CHECK(std::abs(t - 30.0) < 1e-9);  // at the first verdict, two windows in
  std::vector<OrbitPoint> o;
  for (int i = 0; i <= 300; ++i) o.push_back(orbit(0.1 * i));
  const auto v = judge(mean, o);
  REQUIRE(v.stationary);
  // the window's 151 samples hold one more at phase 0 than a whole number of periods
  CHECK(std::abs(v.last.z_mean - 5.6) < 0.2 / 151 + 1e-12);
  CHECK(std::abs(v.last.x_mean - 0.01) < 0.002 / 151 + 1e-12);
  CHECK(v.dz_spread < 1e-12);
  // a cycle whose centre drifts by more than the bound per window is not stationary
  auto drifting = [&](double time) {
    OrbitPoint q = orbit(time);
    q.dZ += 2e-3 * time;  // 0.03 per window of 15, above tol x window = 0.015
    return q;
  };
  CHECK(first_stationary(mean, drifting, 150) < 0);
}

namespace {
// bics pair's fit rule replayed on a shipped orbit (dZ in R, estimates every strain unit, flat =
// a quarter of the accuracy of the initial dZ = 1.2 W, from dZ's first maximum on): the first
// time it calls the pair stationary, with or without the condition on dX; -1 if never
struct Stop {
  double t = -1.0, dz0 = 0.0;
};
Stop replay(const std::string& file, double W, bool dx_condition) {
  std::ifstream in(std::string(BICS_SOURCE_DIR) + "/" + file);
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  const double accuracy = 0.01, L = 20.0;
  bics::diagnostics::LimitEstimator est(L, 0.25 * accuracy * 1.2 * W, true);
  std::vector<OrbitPoint> orbit;
  while (std::getline(in, line)) {
    OrbitPoint q{};
    REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf", &q.t, &q.dX, &q.dZ) == 3);
    orbit.push_back(q);
    est.add(q.t, q.dZ);
    if ((orbit.size() - 1) % 10 != 0) continue;
    const bics::diagnostics::LimitEstimate e = est.update();
    const bool stop = dx_condition ? bics::diagnostics::fit_rule_stationary(e, accuracy, orbit, L)
                                   : e.valid && e.error <= accuracy * std::abs(e.value);
    if (stop) return {q.t, e.value};
  }
  return {};
}
}  // namespace

TEST_CASE("fit rule: a pair resting on a plateau after its overshoot, dX through zero, is not stationary",
          "[diagnostics]") {
  // data/states/pair-bending, bics pair's capsules with bending from dZ = 1.2 W: at W = 6 the pair
  // overshoots far and its dZ rests near 2.75 W while dX passes through zero; the fit alone took
  // that for the limit at t = 407 (the run stopped there). With dX > 0 asked over the last fit
  // window it is not stationary by the end of the orbit; the pairs at W = 2.9 and 3.5, whose dX
  // stays positive, stop where they did (pair.csv: t = 98, 168 and 300, 1.8456, 1.8379 and 1.8324 W)
  const Stop w6 = replay("data/states/pair-bending/orbit-W6.00.csv", 6.0, false);
  CHECK(w6.t == Approx(407.0));
  CHECK(w6.dz0 / 6.0 == Approx(2.7487).margin(1e-4));
  CHECK(replay("data/states/pair-bending/orbit-W6.00.csv", 6.0, true).t < 0);
  for (const auto& [W, t, z] :
       {std::tuple{2.9, 98.0, 1.8456}, std::tuple{3.5, 168.0, 1.8379}, std::tuple{4.0, 300.0, 1.8324}}) {
    char name[64];
    std::snprintf(name, sizeof name, "data/states/pair-bending/orbit-W%.2f.csv", W);
    const Stop s = replay(name, W, true);
    INFO("W = " << W << ": t = " << s.t << ", dZ0 = " << s.dz0 / W << " W");
    CHECK(s.t == Approx(t));
    CHECK(s.dz0 / W == Approx(z).margin(1e-4));
  }
}
