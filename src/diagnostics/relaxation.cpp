#include "bics/diagnostics/relaxation.hpp"

#include <algorithm>
#include <cmath>

#include "bics/util/error.hpp"

namespace bics::diagnostics {

namespace {
struct Linear {
  double limit, amplitude, ss;  // Z, B at the window's end, sum of squared residuals
};
// Z and B of the fit for one tau: the basis exp(-(t - t0)/tau) lies in (0, 1] over the window, and
// centred sums keep the 2x2 least-squares problem well conditioned for any tau
Linear fit_linear(const std::vector<double>& t, const std::vector<double>& y, double tau) {
  const std::size_t n = t.size();
  const double t0 = t.front();
  double em = 0.0, ym = 0.0;
  for (std::size_t i = 0; i < n; ++i) em += std::exp(-(t[i] - t0) / tau), ym += y[i];
  em /= double(n), ym /= double(n);
  double see = 0.0, sey = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = std::exp(-(t[i] - t0) / tau) - em, d = y[i] - ym;
    see += e * e, sey += e * d, syy += d * d;
  }
  const double b = see > 0.0 ? sey / see : 0.0;
  return {ym - b * em, b * std::exp(-(t.back() - t0) / tau), std::max(syy - b * sey, 0.0)};
}
}  // namespace

RelaxationFit fit_relaxation(const std::vector<double>& t, const std::vector<double>& y, double tau_min,
                             double tau_max) {
  require(t.size() == y.size() && t.size() >= 4, "fit_relaxation: needs at least four points");
  require(tau_min > 0.0 && tau_max > tau_min, "fit_relaxation: needs 0 < tau_min < tau_max");
  constexpr int kGrid = 200;
  const double lmin = std::log(tau_min), lmax = std::log(tau_max), h = (lmax - lmin) / (kGrid - 1);
  int best = 0;
  double best_ss = INFINITY;
  for (int k = 0; k < kGrid; ++k) {
    const double ss = fit_linear(t, y, std::exp(lmin + k * h)).ss;
    if (ss < best_ss) best_ss = ss, best = k;
  }
  RelaxationFit f;
  f.resolved = best > 0 && best < kGrid - 1;
  // golden-section search in log tau between the best grid point's neighbours
  double a = lmin + std::max(best - 1, 0) * h, b = lmin + std::min(best + 1, kGrid - 1) * h;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = fit_linear(t, y, std::exp(c)).ss, fd = fit_linear(t, y, std::exp(d)).ss;
  for (int it = 0; it < 60 && b - a > 1e-10; ++it) {
    if (fc < fd)
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = fit_linear(t, y, std::exp(c)).ss;
    else
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = fit_linear(t, y, std::exp(d)).ss;
  }
  f.tau = std::exp(0.5 * (a + b));
  const Linear l = fit_linear(t, y, f.tau);
  f.limit = l.limit, f.amplitude = l.amplitude, f.rms = std::sqrt(l.ss / double(t.size()));
  return f;
}

LimitEstimator::LimitEstimator(double window, double flat, bool from_first_maximum)
    : window_(window), flat_(flat), t_max_(from_first_maximum ? NAN : 0.0) {
  require(window > 0.0, "LimitEstimator: the window must be positive");
}

// the running mean over [t_k - L/4, t_k + L/4] at every t_k whose window the data cover; the
// first maximum it passes by more than flat
void LimitEstimator::find_first_maximum() {
  const double h = 0.25 * window_;
  double best = -INFINITY;
  std::size_t i_best = 0, lo = 0, hi = 0;
  double sum = 0.0;
  for (std::size_t k = 0; k < t_.size(); ++k) {
    const double eps = 1e-9 * std::max(1.0, std::abs(t_[k]));
    if (t_[k] + h > t_.back() + eps) return;
    while (hi < t_.size() && t_[hi] <= t_[k] + h + eps) sum += y_[hi++];
    while (t_[lo] < t_[k] - h - eps) sum -= y_[lo++];
    const double s = sum / double(hi - lo);
    if (s > best) {
      best = s, i_best = k;
    } else if (s < best - flat_) {
      t_max_ = t_[i_best], i_max_ = i_best;
      return;
    }
  }
}

void LimitEstimator::add(double t, double y) {
  require(t_.empty() || t > t_.back(), "LimitEstimator: times must increase");
  t_.push_back(t), y_.push_back(y);
}

LimitEstimate LimitEstimator::update() {
  LimitEstimate e;
  if (t_.empty()) return e;
  e.t = t_.back();
  const double L = window_;
  const double eps = 1e-9 * std::max(1.0, std::abs(e.t));
  if (std::isnan(t_max_)) find_first_maximum();
  if (std::isnan(t_max_) && flat_ > 0.0 && e.t - t_.front() >= 2.0 * L - eps) {
    // at rest since the start (started at its limit): its fits are its mean. Not at rest over a
    // recent stretch only: a slow series can rest for long on its way (a capsule pair at W = 6
    // stays within 0.1 % at 2.75 W for 40 strain units while dX decays to zero)
    const auto [lo, hi] = std::minmax_element(y_.begin(), y_.end());
    if (*hi - *lo <= flat_) t_max_ = t_.front(), i_max_ = 0;
  }
  if (std::isnan(t_max_)) return e;
  if (e.t - t_[i_max_] < 2.5 * L - eps) return e;
  double lo = INFINITY, hi = -INFINITY, sum = 0.0;
  for (double f : {1.0, 1.5, 2.0}) {
    const auto first = std::lower_bound(t_.begin(), t_.end(), e.t - f * L - eps);
    const std::size_t i0 = std::size_t(first - t_.begin());
    const std::vector<double> t(t_.begin() + long(i0), t_.end()), y(y_.begin() + long(i0), y_.end());
    if (t.size() < 8) return e;
    double z;
    const auto [ymin, ymax] = std::minmax_element(y.begin(), y.end());
    if (*ymax - *ymin <= flat_) {
      z = 0.0;
      for (double v : y) z += v;
      z /= double(y.size());
    } else {
      const RelaxationFit fit = fit_relaxation(t, y, f * L / 20.0, 20.0 * f * L);
      if (!fit.resolved) {
        history_.push_back(e);
        return e;
      }
      z = fit.limit;
    }
    lo = std::min(lo, z), hi = std::max(hi, z), sum += z;
  }
  e.value = sum / 3.0;
  e.error = hi - lo;
  e.fitted = true;
  // the change since the estimate L/2 earlier; without one the estimate has no error bar yet
  LimitEstimate before;
  for (const LimitEstimate& h : history_)
    if (h.t <= e.t - 0.5 * L + eps) before = h;
  history_.push_back(e);
  if (!before.fitted || before.t < e.t - L - eps) return e;
  e.error = std::max(e.error, std::abs(e.value - before.value));
  e.valid = true;
  history_.back() = e;
  return e;
}

}  // namespace bics::diagnostics
