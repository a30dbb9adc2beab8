// The limit of a relaxing series (bics pair --rule fit): fits of known exponentials, and the
// estimator on a real capsule-pair orbit whose stationary distance is known from longer runs.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "bics/diagnostics/relaxation.hpp"

using bics::diagnostics::fit_relaxation;
using bics::diagnostics::LimitEstimate;
using bics::diagnostics::LimitEstimator;

namespace {
// the first estimate whose error bar is within `accuracy` of its value, as bics pair stops
LimitEstimate first_within(LimitEstimator& est, double accuracy) {
  for (const LimitEstimate& e : est.history())
    if (e.valid && e.error <= accuracy * std::abs(e.value)) return e;
  return {};
}
}  // namespace

TEST_CASE("fit_relaxation recovers an exponential's limit, amplitude and rate", "[diagnostics]") {
  std::vector<double> t, y;
  for (int i = 0; i <= 400; ++i) t.push_back(30.0 + 0.1 * i), y.push_back(1.87 + 0.3 * std::exp(-t.back() / 45.0));
  // tau is the minimizer of a smooth residual, found by golden-section search: to about the
  // square root of the machine precision, and Z with it
  const auto f = fit_relaxation(t, y, 2.0, 800.0);
  CHECK(f.resolved);
  CHECK(f.limit == Approx(1.87).epsilon(1e-7));
  CHECK(f.tau == Approx(45.0).epsilon(1e-6));
  CHECK(f.amplitude == Approx(0.3 * std::exp(-70.0 / 45.0)).epsilon(1e-6));
  CHECK(f.rms < 1e-10);
  // approached from below, and a fast rate: the same
  for (std::size_t i = 0; i < t.size(); ++i) y[i] = 5.0 - 2.0 * std::exp(-(t[i] - 30.0) / 3.0);
  const auto g = fit_relaxation(t, y, 2.0, 800.0);
  CHECK(g.resolved);
  CHECK(g.limit == Approx(5.0).epsilon(1e-7));
  CHECK(g.tau == Approx(3.0).epsilon(1e-6));
}

TEST_CASE("fit_relaxation: a series that does not decay in the window is not resolved", "[diagnostics]") {
  std::vector<double> t, y;
  for (int i = 0; i <= 200; ++i) t.push_back(0.1 * i), y.push_back(2.0 - 0.01 * t.back());  // a steady drift
  CHECK_FALSE(fit_relaxation(t, y, 1.0, 400.0).resolved);
}

TEST_CASE("LimitEstimator: a noisy relaxation's limit within its error bar", "[diagnostics]") {
  // Z + B e^(-t/tau) plus an oscillation like a capsule pair's shape oscillation (0.003 R at
  // a period of 7 strain units, and a slower one)
  const double Z = 5.6, tau = 40.0;
  for (double accuracy : {0.02, 0.01, 0.005}) {
    LimitEstimator est(20.0);
    LimitEstimate stop;
    for (int i = 0; i <= 3000 && !stop.valid; ++i) {
      const double t = 0.1 * i;
      est.add(t, Z + 0.4 * std::exp(-t / tau) + 0.003 * std::sin(2 * M_PI * t / 7.0) +
                     0.002 * std::sin(2 * M_PI * t / 17.3 + 1.0));
      if (i % 10 == 0) {
        const LimitEstimate e = est.update();
        if (e.valid && e.error <= accuracy * e.value) stop = e;
      }
    }
    INFO("accuracy " << accuracy << ": stopped at t = " << stop.t << " with " << stop.value << " +- " << stop.error);
    REQUIRE(stop.valid);
    CHECK(std::abs(stop.value - Z) <= stop.error);
    // and no later than the series itself comes within the accuracy of its limit, or than the
    // estimator's first answer (2.5 windows of data and the estimate L/2 before)
    CHECK(stop.t <= std::max(60.0, tau * std::log(0.4 / (accuracy * Z))));
  }
}

TEST_CASE("LimitEstimator: a flat series is its own limit", "[diagnostics]") {
  LimitEstimator est(5.0, 1e-3);
  LimitEstimate e;
  for (int i = 0; i <= 200; ++i) {
    est.add(0.1 * i, 3.0 + 2e-4 * std::sin(0.7 * i));
    if (i % 10 == 0) e = est.update();
  }
  REQUIRE(e.valid);
  CHECK(e.value == Approx(3.0).margin(2e-4));
  CHECK(e.error < 1e-4);
}

TEST_CASE("LimitEstimator on a capsule pair's orbit (W = 3 R, data/states/pair-approach-3)", "[diagnostics]") {
  // bics pair's default capsules from dZ = 1.2 W, run to t = 150: the pair overshoots to 1.976 W
  // at t = 39.7 and relaxes slowly. The stationary distance of the neighbouring gaps is 1.868 W
  // (W = 2.9) and 1.866 W (W = 3.5) (docs/validation.md); dZ itself comes within 1 % of 1.867 W
  // at t = 115.
  std::ifstream in(std::string(BICS_SOURCE_DIR) + "/data/states/pair-approach-3/orbit-W3.00.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  LimitEstimator est(20.0), turned(20.0, 0.0, true);  // turned: from dZ's first maximum on, as bics pair
  double t_within = -1.0;                             // when dZ itself is within 1 % of the reference
  const double W = 3.0, ref = 1.867;
  for (int k = 0; std::getline(in, line); ++k) {
    double t, dx, dz;
    REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &dx, &dz) == 3);
    est.add(t, dz / W), turned.add(t, dz / W);
    if (t_within < 0 && std::abs(dz / W - ref) <= 0.01 * ref && t > 60) t_within = t;
    if (k % 10 == 0) est.update(), turned.update();
  }
  // from the first maximum (t = 36.8) the same stops at 1 % and 0.5 %, at 2 % one unit later
  // (python/tests/test_relaxation.py checks these values against bics.relaxation)
  CHECK(turned.first_maximum() == Approx(36.8));
  for (double accuracy : {0.02, 0.01, 0.005}) {
    const LimitEstimate a = first_within(est, accuracy), b = first_within(turned, accuracy);
    INFO("accuracy " << accuracy << ": from the maximum t = " << b.t << ", " << b.value << " +- " << b.error);
    REQUIRE(b.valid);
    if (accuracy < 0.02) CHECK((b.t == a.t && b.value == a.value && b.error == a.error));
  }
  const LimitEstimate b2 = first_within(turned, 0.02);
  CHECK(b2.t == 97.0);
  CHECK(b2.value == Approx(1.87066).margin(1e-5));
  CHECK(b2.error == Approx(0.0282475).margin(1e-6));
  REQUIRE(t_within == Approx(115.0).margin(1.0));
  for (double accuracy : {0.02, 0.01, 0.005}) {
    const LimitEstimate stop = first_within(est, accuracy);
    INFO("accuracy " << accuracy << ": t = " << stop.t << ", " << stop.value << " +- " << stop.error << " W");
    REQUIRE(stop.valid);
    CHECK(std::abs(stop.value - ref) <= stop.error + 0.001);  // the reference known to 0.001 W
    if (accuracy >= 0.01) CHECK(stop.t < t_within);
  }
}

TEST_CASE("LimitEstimator from the first maximum: an overshoot's limit, and no maximum no estimate", "[diagnostics]") {
  // from below, over its limit Z = 5.5 to a maximum of 5.69 at t = 29.4, then back from above:
  // Z + a e^(-t/40) - b e^(-t/8)
  const double Z = 5.5;
  auto y = [&](double t) { return Z + 0.5 * std::exp(-t / 40.0) - 1.9 * std::exp(-t / 8.0); };
  auto first_stop = [&](LimitEstimator& est, double accuracy) {
    for (int i = 0; i <= 3000; ++i) {
      est.add(0.1 * i, y(0.1 * i));
      if (i % 10 == 0) {
        const LimitEstimate e = est.update();
        if (e.valid && e.error <= accuracy * std::abs(e.value)) return e;
      }
    }
    return LimitEstimate{};
  };
  const double flat = 0.25 * 0.01 * 4.0;  // as bics pair: a quarter of the accuracy of the start
  LimitEstimator turned(20.0, flat, true);
  const LimitEstimate s = first_stop(turned, 0.01);
  INFO("from the maximum: t = " << s.t << ", " << s.value << " +- " << s.error << " (maximum at "
                                << turned.first_maximum() << ")");
  REQUIRE(s.valid);
  // the running mean's maximum, over +-5 strain units, lies after the skewed peak's
  CHECK(turned.first_maximum() == Approx(29.4).margin(1.0));
  CHECK(s.t >= turned.first_maximum() + 50.0 - 1e-9);  // 2.5 windows of data after the maximum
  CHECK(std::abs(s.value - Z) <= s.error);
  // a series that rises to its limit without a maximum is never estimated, even where it comes
  // to rest (within flat over the last 40 units at t = 200: it might still turn)
  LimitEstimator rising(20.0, flat, true);
  for (int i = 0; i <= 2000; ++i) rising.add(0.1 * i, Z - 1.4 * std::exp(-0.1 * i / 30.0));
  CHECK_FALSE(rising.update().fitted);
  CHECK(std::isnan(rising.first_maximum()));
  // one started at its limit, at rest within flat since the start, is its own limit
  LimitEstimator resting(20.0, flat, true);
  for (int i = 0; i <= 600; ++i) resting.add(0.1 * i, Z + 0.3 * flat * std::sin(0.9 * i));
  REQUIRE(resting.update().fitted);
  CHECK(resting.first_maximum() == 0.0);
  CHECK(resting.history().back().value == Approx(Z).margin(0.3 * flat));
  // one that falls from the start has its maximum there
  LimitEstimator falling(20.0, flat, true);
  for (int i = 0; i <= 1000; ++i) {
    falling.add(0.1 * i, Z + 0.4 * std::exp(-0.1 * i / 30.0));
    if (i % 10 == 0) falling.update();
  }
  CHECK(falling.first_maximum() == Approx(0.0).margin(1e-12));
  CHECK(falling.history().back().valid);
}

TEST_CASE("LimitEstimator from the first maximum on a pair's rise at W = 3.5 (tests/data/pair-approach-3.5)",
          "[diagnostics]") {
  // bics pair's default pair at W = 3.5 to t = 60, where dZ reaches its first maximum near 2.04 W
  // on the way to its distance: the estimator without the first maximum called 2.0445 +- 0.0140 W
  // there; from the first maximum on it makes no estimate yet
  std::ifstream in(std::string(BICS_SOURCE_DIR) + "/tests/data/pair-approach-3.5/orbit-W3.50.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  const double W = 3.5, flat = 0.25 * 0.01 * 1.2 * W;
  LimitEstimator plain(20.0, flat), turned(20.0, flat, true);
  for (int k = 0; std::getline(in, line); ++k) {
    double t, dx, dz;
    REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &dx, &dz) == 3);
    plain.add(t, dz), turned.add(t, dz);
    if (k % 10 == 0) plain.update(), turned.update();
  }
  const LimitEstimate p = first_within(plain, 0.01);
  REQUIRE(p.valid);
  CHECK(p.value / W == Approx(2.0445).margin(1e-4));
  CHECK_FALSE(first_within(turned, 0.01).valid);
  CHECK(std::isnan(turned.first_maximum()));
}
