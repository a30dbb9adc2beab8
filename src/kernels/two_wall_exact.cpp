#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "bics/kernels/two_wall.hpp"
#include "bics/sh/grid.hpp"
#include "bics/util/error.hpp"
#include "bics/util/log.hpp"
#include "liron_mochon.hpp"

namespace bics::kernels {

namespace {
using Vec17 = std::array<double, 17>;

struct Rule {
  std::vector<double> t, w;  // Gauss-Legendre on [0, 1]
  explicit Rule(int n) {
    sh::gauss_legendre(n, t, w);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = 0.5 * (t[i] + 1.0), w[i] *= 0.5;
  }
};
const Rule& rule16() {
  static const Rule r(16);
  return r;
}

// The 17 integrands of the image (optionally minus the lower wall's Blake image) at one k.
Vec17 integrand(double k, double rho, double xt, double xs, double H, bool subtract_blake) {
  lm::Values v = lm::evaluate(lm::image_modes(k, xs, H), xt, H);
  if (subtract_blake) lm::subtract(v, lm::wall_images(k, xs, xt, H));
  Vec17 f;
  lm::integrands(k, rho, v, f.data());
  return f;
}

Vec17 panel(double a, double b, double rho, double xt, double xs, double H, bool sub) {
  const Rule& r = rule16();
  Vec17 s{};
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    const Vec17 f = integrand(a + (b - a) * r.t[i], rho, xt, xs, H, sub);
    for (int c = 0; c < 17; ++c) s[c] += (b - a) * r.w[i] * f[c];
  }
  return s;
}

// error blocks: values, rho-derivatives, x-derivatives, pressure
constexpr int block_of[17] = {0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 3, 3};
}  // namespace

TwoWallExact::TwoWallExact(double gap, double tol) : W_(gap), tol_(tol) {
  require(gap > 0.0, "the two-wall kernel needs a positive gap W");
  require(tol > 0.0 && tol < 1e-2, "two-wall exact evaluator: the tolerance must lie in (0, 1e-2)");
}

WallScalars TwoWallExact::correction(double rho, double xt, double xs) const { return integrate(rho, xt, xs, false); }

WallScalars TwoWallExact::remainder(double rho, double xt, double xs) const { return integrate(rho, xt, xs, true); }

WallScalars TwoWallExact::integrate(double rho, double xt_paper, double xs_paper, bool sub) const {
  log::Scope scope(log::event("KernelTwoWallExact"));
  const double H = W_, xt = xt_paper + 0.5 * H, xs = xs_paper + 0.5 * H;
  require(xs > 0.0 && xs < H && xt >= 0.0 && xt <= H && rho >= 0.0,
          "two-wall kernel: source and target must lie between the walls (|x| < W/2)");
  // The integrands decay like exp(-k d), d the wall-normal distance to the nearest image.
  const double d_low = xt + xs, d_up = 2.0 * H - xt - xs;
  const double d = sub ? 2.0 * H - std::abs(xt - xs) : std::min(d_low, d_up);
  const double kmax = 46.0 / d;
  // initial panels: resolve the decay, the Bessel oscillation and the scale 1/H
  double w0 = std::min(1.0 / d, 1.0 / H);
  if (rho > 0.0) w0 = std::min(w0, 3.0 / rho);
  std::vector<std::pair<double, double>> todo;
  // geometric panels towards k = 0, where the integrands are smooth but not analytic in general
  double a = 0.0;
  for (int j = 12; j >= 1; --j) {
    const double b = w0 * std::ldexp(1.0, -j);
    todo.push_back({a, b});
    a = b;
  }
  for (; a < kmax; a += w0) todo.push_back({a, std::min(a + w0, kmax)});
  // first pass for the scale of each block
  std::vector<Vec17> coarse(todo.size());
  std::array<double, 4> scale{};
  Vec17 total{};
  for (std::size_t i = 0; i < todo.size(); ++i) {
    coarse[i] = panel(todo[i].first, todo[i].second, rho, xt, xs, H, sub);
    for (int c = 0; c < 17; ++c) total[c] += coarse[i][c];
  }
  for (int c = 0; c < 17; ++c) scale[block_of[c]] = std::max(scale[block_of[c]], std::abs(total[c]));
  for (int c = 0; c < 17; ++c) {
    double s = 0.0;
    for (const auto& p : coarse) s = std::max(s, std::abs(p[c]));
    scale[block_of[c]] = std::max(scale[block_of[c]], 1e-3 * s);  // guard against cancellation to ~0
  }
  // global adaptive bisection: split the panel with the largest error estimate (|halves - whole|,
  // relative to the block scales) until the estimates sum below tol
  struct Item {
    double a, b;
    Vec17 whole, halves;
    double err;
  };
  auto make = [&](double lo, double hi, const Vec17& whole) {
    const double m = 0.5 * (lo + hi);
    const Vec17 l = panel(lo, m, rho, xt, xs, H, sub), r = panel(m, hi, rho, xt, xs, H, sub);
    Item it{lo, hi, whole, {}, 0.0};
    for (int c = 0; c < 17; ++c) {
      it.halves[c] = l[c] + r[c];
      it.err = std::max(it.err, std::abs(it.halves[c] - whole[c]) / scale[block_of[c]]);
    }
    return it;
  };
  auto cmp = [](const Item& x, const Item& y) { return x.err < y.err; };
  std::vector<Item> heap;
  double err_sum = 0.0;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    heap.push_back(make(todo[i].first, todo[i].second, coarse[i]));
    err_sum += heap.back().err;
  }
  std::make_heap(heap.begin(), heap.end(), cmp);
  for (int iter = 0; iter < 20000 && err_sum > tol_; ++iter) {
    std::pop_heap(heap.begin(), heap.end(), cmp);
    const Item it = heap.back();
    heap.pop_back();
    err_sum -= it.err;
    if (it.b - it.a < 1e-14 * kmax) {  // cannot split further: keep its best value
      heap.push_back(it);
      std::push_heap(heap.begin(), heap.end(), cmp);
      break;
    }
    const double m = 0.5 * (it.a + it.b);
    for (auto [a0, b0] : {std::pair{it.a, m}, std::pair{m, it.b}}) {
      heap.push_back(make(a0, b0, panel(a0, b0, rho, xt, xs, H, sub)));
      err_sum += heap.back().err;
      std::push_heap(heap.begin(), heap.end(), cmp);
    }
  }
  Vec17 result{};
  for (const Item& it : heap)
    for (int c = 0; c < 17; ++c) result[c] += it.halves[c];
  WallScalars s;
  for (int i = 0; i < 5; ++i) {
    s.g[i] = result[i];
    s.g_rho[i] = result[5 + i];
    s.g_x[i] = result[10 + i];
  }
  s.p[0] = result[15];
  s.p[1] = result[16];
  return s;
}

}  // namespace bics::kernels
