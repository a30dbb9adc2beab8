// The output schedule of bics run over long runs and across resumes: the output times as their
// index k times the interval, against the fixed steps' times (the time as a product of the step
// count, solver/simulation.cpp).
#include <catch2/catch.hpp>
#include <vector>

#include "bics/io/run_writer.hpp"

using bics::io::OutputTimes;

namespace {
// the steps at which a run of fixed steps dt from step n0 (its time t0 = n0 dt, as a checkpoint
// holds it; the times then t0 + n dt) to step n_end writes its rows
std::vector<long> output_steps(double dt, double every, long n0, long n_end) {
  const double t0 = double(n0) * dt;
  OutputTimes out(every, t0);
  std::vector<long> steps;
  for (long n = 1; n0 + n <= n_end; ++n) {
    const double t = t0 + double(n) * dt;
    if (out.due(t, dt)) steps.push_back(n0 + n), out.advance();
  }
  return steps;
}
}  // namespace

TEST_CASE("Output times: every row on its step over long runs, the same after any resume", "[io]") {
  // the default scene's 1000 strain units (dt 0.02, a row every 0.1: a sum of 0.1's missed t =
  // 389.5 and put every later row one step late), the soak scene's (dt 0.01), and a coarser pair
  struct Case {
    double dt, every;
    long steps;
  };
  for (const Case c : {Case{0.02, 0.1, 50000}, Case{0.01, 0.1, 100000}, Case{0.05, 1.0, 20000}}) {
    const long per = std::lround(c.every / c.dt);
    const std::vector<long> full = output_steps(c.dt, c.every, 0, c.steps);
    REQUIRE(long(full.size()) == c.steps / per);
    for (std::size_t k = 0; k < full.size(); ++k) REQUIRE(full[k] == long(k + 1) * per);
    // resumed at every tenth of the run, and at steps between two rows
    for (long n0 = 0; n0 < c.steps; n0 += c.steps / 10 + 3) {
      const std::vector<long> part = output_steps(c.dt, c.every, n0, c.steps);
      std::vector<long> tail;
      for (long s : full)
        if (s > n0) tail.push_back(s);
      INFO("dt " << c.dt << ", every " << c.every << ", resumed at step " << n0);
      CHECK(part == tail);
    }
  }
}
