#pragma once
// Whether a pair's orbit (t, dX, dZ) has come to rest by its spread over a window: bics pair's
// --rule range (the values themselves) and --rule mean (their means over the last two windows,
// for a pair in a limit cycle, whose cells' shapes oscillate); and the default rule's test of an
// estimate of the limit (diagnostics/relaxation.hpp's LimitEstimator).
#include <vector>

#include "bics/diagnostics/relaxation.hpp"

namespace bics::diagnostics {

struct OrbitPoint {
  double t, dX, dZ;
};

/// range and mean of dX and dZ over the orbit points with t in [t0, t1]
struct WindowStats {
  double x_lo, x_hi, z_lo, z_hi, x_mean, z_mean;
  int points;
};
WindowStats window_stats(const std::vector<OrbitPoint>& orbit, double t0, double t1);

/// range: over the last `window` time units dZ and dX each stay within tol x window (a
/// least-squares slope alone is also small at the turning point of an overshoot), and dX also
/// within dx_rel of its size (or 1 % of tol x window; dx_rel = 0 drops this bound): late in a run
/// dZ grows by about 2 dX per strain unit while migration takes dX down exponentially, slowly at
/// wide gaps, which the absolute bound alone takes for a fixed point.
/// mean: the means over the last two windows within those bounds of each other (dX's relative
/// bound on the last window's mean).
struct WindowRule {
  enum class Kind { range, mean } kind = Kind::range;
  double window = 5.0, tol = 1e-3, dx_rel = 0.05;
};

struct WindowVerdict {
  bool judged = false;      // the orbit spans two windows (no verdict before)
  bool stationary = false;  //
  double dz_spread = 0.0;   // dZ's range over the last window (range) or change of its mean (mean)
  WindowStats last{};       // the last window's statistics (mean reports their means)
};
/// the verdict at the orbit's last point
WindowVerdict judge(const WindowRule& rule, const std::vector<OrbitPoint>& orbit);

/// bics pair's fit rule at the orbit's last point, given the estimate of dZ's limit made there:
/// its error bar within `accuracy` of its value, and dX > 0 at every orbit point of the last
/// `window` time units. The paper's theory puts the downstream cell of a stable pair above the
/// mid-plane (dX0/W ~ (R/W)^3 > 0), as every stationary pair bics has found; after an overshoot
/// the pair's dZ can rest on a plateau while dX passes through zero, which the fit alone takes
/// for the limit (at W = 6 from dZ = 1.2 W: 2.75 W at t = 407, dX = -1.3e-4 R).
bool fit_rule_stationary(const LimitEstimate& e, double accuracy, const std::vector<OrbitPoint>& orbit, double window);

}  // namespace bics::diagnostics
