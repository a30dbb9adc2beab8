#include "bics/diagnostics/stationarity.hpp"

#include <algorithm>
#include <cmath>

namespace bics::diagnostics {

WindowStats window_stats(const std::vector<OrbitPoint>& orbit, double t0, double t1) {
  WindowStats w{INFINITY, -INFINITY, INFINITY, -INFINITY, 0.0, 0.0, 0};
  for (const OrbitPoint& q : orbit)
    if (q.t >= t0 - 1e-9 && q.t <= t1 + 1e-9) {
      w.x_lo = std::min(w.x_lo, q.dX), w.x_hi = std::max(w.x_hi, q.dX);
      w.z_lo = std::min(w.z_lo, q.dZ), w.z_hi = std::max(w.z_hi, q.dZ);
      w.x_mean += q.dX, w.z_mean += q.dZ, ++w.points;
    }
  if (w.points > 0) w.x_mean /= w.points, w.z_mean /= w.points;
  return w;
}

WindowVerdict judge(const WindowRule& rule, const std::vector<OrbitPoint>& orbit) {
  WindowVerdict v;
  if (orbit.empty() || orbit.back().t < 2 * rule.window) return v;
  const double t = orbit.back().t, bound = rule.tol * rule.window;
  v.judged = true;
  v.last = window_stats(orbit, t - rule.window, t);
  const bool mean = rule.kind == WindowRule::Kind::mean;
  const double dx_ref = mean ? v.last.x_mean : orbit.back().dX;
  const double x_bound =
      std::min(rule.dx_rel > 0 ? std::max(rule.dx_rel * std::abs(dx_ref), 1e-2 * bound) : bound, bound);
  if (!mean) {
    v.dz_spread = v.last.z_hi - v.last.z_lo;
    v.stationary = v.dz_spread < bound && v.last.x_hi - v.last.x_lo < x_bound;
  } else {
    const WindowStats prev = window_stats(orbit, t - 2 * rule.window, t - rule.window);
    v.dz_spread = std::abs(v.last.z_mean - prev.z_mean);
    v.stationary = v.dz_spread < bound && std::abs(v.last.x_mean - prev.x_mean) < x_bound;
  }
  return v;
}

bool fit_rule_stationary(const LimitEstimate& e, double accuracy, const std::vector<OrbitPoint>& orbit, double window) {
  if (!e.valid || orbit.empty() || e.error > accuracy * std::abs(e.value)) return false;
  const double t0 = orbit.back().t - window - 1e-9;
  for (auto it = orbit.rbegin(); it != orbit.rend() && it->t >= t0; ++it)
    if (!(it->dX > 0)) return false;
  return true;
}

}  // namespace bics::diagnostics
