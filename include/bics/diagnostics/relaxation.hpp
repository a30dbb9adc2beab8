#pragma once
// The limit of a quantity that relaxes towards a stationary value, y(t) -> Z, estimated before it
// gets there: bics pair's stopping rule (--rule fit) and its reported distance with an error bar.
#include <vector>

namespace bics::diagnostics {

/// The least-squares fit y(t) = Z + B exp(-(t - t1)/tau), with
/// t1 the last time of the window, so that B is the distance from the limit at t1. tau is found by
/// variable projection (Z and B linear for each tau) on a geometric grid in [tau_min, tau_max],
/// refined by golden-section search. resolved: the best tau lies inside the bounds (a fit at a
/// bound saw no decay, or one faster than the sampling).
struct RelaxationFit {
  double limit = 0.0, amplitude = 0.0, tau = 0.0, rms = 0.0;
  bool resolved = false;
};
RelaxationFit fit_relaxation(const std::vector<double>& t, const std::vector<double>& y, double tau_min,
                             double tau_max);

/// An estimate of the limit at the time it was made: fitted once the fits are resolved, valid once
/// it also has its error bar.
struct LimitEstimate {
  double t = 0.0, value = 0.0, error = 0.0;
  bool fitted = false, valid = false;
};

/// Estimates the limit of a series as it grows. At time t it fits the last L, 1.5 L and 2 L time
/// units (L = window) with tau in [L/20, 20 L]; the estimate is the mean of the three limits, and
/// its error bar the larger of their spread and the change since the estimate made L/2 earlier
/// (or up to L earlier, the latest one made by then; an estimate that still moves is not yet an
/// answer). A window whose values stay within `flat` of each other counts as resolved with its
/// mean as the limit (no decay to fit). No estimate before 2 L + L/2 time units of data, or while
/// one of the fits is not resolved.
///
/// A series that overshoots its limit looks, at its turning point, like one that has come to
/// rest there. With `from_first_maximum` the estimator uses only the data from the series' first
/// maximum on: the maximum of its running mean over L/2 (centred), confirmed once that mean has
/// fallen more than `flat` below it, or, for a series started at its limit, once it has stayed
/// within `flat` since the start for 2 L; no estimate before then. A series that falls from the
/// start has its maximum at the start; one that rises to its limit without overshooting is never
/// estimated (bics pair: its pairs start below their distance and overshoot it).
class LimitEstimator {
 public:
  explicit LimitEstimator(double window, double flat = 0.0, bool from_first_maximum = false);
  void add(double t, double y);
  /// the estimate at the latest time added (kept, so that later estimates can see its change)
  LimitEstimate update();
  const std::vector<LimitEstimate>& history() const { return history_; }
  double window() const { return window_; }
  /// the time of the first maximum, once confirmed (from_first_maximum); NaN before
  double first_maximum() const { return t_max_; }

 private:
  void find_first_maximum();
  double window_, flat_;
  double t_max_;           // NaN until the first maximum is confirmed (0 without from_first_maximum)
  std::size_t i_max_ = 0;  // the data from the first maximum on
  std::vector<double> t_, y_;
  std::vector<LimitEstimate> history_;
};

}  // namespace bics::diagnostics
