#include "bics/kernels/two_wall_spectral.hpp"

#include <algorithm>
#include <cmath>

#include "bics/kernels/screened.hpp"
#include "bics/util/error.hpp"
#include "liron_mochon.hpp"

namespace bics::kernels {

namespace {
using cd = std::complex<double>;
constexpr cd I(0.0, 1.0);

// 4 sum_j dk e^(i kn_j delta) sym(kn_j) w(q_j)/q_j^2, q = k^2 + kn^2, w = (1 + q/(4 xi^2)) e^(-q/(4 xi^2)):
// (1/(2 pi)) int dkn e^(i kn delta) 8 pi sym w/q^2, the lateral transform at height difference delta
// of the screened singularity whose three-dimensional transform is -sym chi^ (chi^ = -8 pi w/q^2).
// The trapezoid rule converges like exp(-2 pi k/dk) (the double poles at kn = +-i k) and the
// Gaussian ends the range. The nodes and weights depend on k only (Nodes, made once per k); the
// phases e^(i j dk delta) by recurrence, the terms +j and -j together.
struct Nodes {
  double dk = 0.0;
  std::vector<double> kn, q, w;  // j = 0 ... n
  Nodes(double k, double xi) {
    const double a = 1.0 / (4.0 * xi * xi);
    dk = std::min(k, xi) / 6.0;
    const int n = int(std::ceil(2.0 * xi * std::sqrt(46.0) / dk));
    for (int j = 0; j <= n; ++j) {
      const double x = j * dk, qq = k * k + x * x;
      kn.push_back(x), q.push_back(qq), w.push_back(4.0 * dk * (1.0 + a * qq) * std::exp(-a * qq) / (qq * qq));
    }
  }
};

template <class Sym>
TwoWallSpectral::Mode transform(const Nodes& nd, double delta, const Sym& sym) {
  TwoWallSpectral::Mode m{};
  const cd step = std::polar(1.0, nd.dk * delta);
  cd e = 1.0;
  for (std::size_t j = 0; j < nd.kn.size(); ++j) {
    const TwoWallSpectral::Mode p = sym(nd.kn[j], nd.q[j]);
    if (j == 0) {
      m.nn += nd.w[0] * p.nn, m.nk += nd.w[0] * p.nk, m.kn += nd.w[0] * p.kn, m.kk += nd.w[0] * p.kk,
          m.tt += nd.w[0] * p.tt;
    } else {
      const TwoWallSpectral::Mode r = sym(-nd.kn[j], nd.q[j]);
      const cd ep = nd.w[j] * e, em = nd.w[j] * std::conj(e);
      m.nn += ep * p.nn + em * r.nn, m.nk += ep * p.nk + em * r.nk, m.kn += ep * p.kn + em * r.kn;
      m.kk += ep * p.kk + em * r.kk, m.tt += ep * p.tt + em * r.tt;
    }
    e *= step;
  }
  return m;
}

// the screened Stokeslet: sym = -(-q delta + kappa kappa), kappa = (kn, k, 0)
TwoWallSpectral::Mode stokeslet_mode(const Nodes& nd, double k, double delta) {
  return transform(nd, delta, [k](double kn, double q) {
    return TwoWallSpectral::Mode{k * k, -kn * k, -kn * k, kn * kn, q};
  });
}

// a wall's screened Blake image in the wall's frame (normal into the fluid), source at height h,
// target at height x: from B^ = [q delta_ik - kappa_i kappa_k + 2 h M_k (-(h/2) q kappa_i kappa_k
// + i q kappa_k delta_i3 - i kappa_i kappa_k kappa_3)] chi^ (screened.hpp's operators), phase at
// x + h (the mirror point)
TwoWallSpectral::Mode image_mode(const Nodes& nd, double k, double h, double x) {
  const double k2 = k * k, h2 = h * h;
  return transform(nd, x + h, [=](double kn, double q) {
    TwoWallSpectral::Mode s;
    s.nn = -(k2 + h2 * q * kn * kn - 2.0 * I * h * kn * k2);
    s.kk = -(kn * kn - h2 * q * k2 - 2.0 * I * h * k2 * kn);
    s.tt = -q;
    s.nk = -(-kn * k - h2 * q * kn * k + 2.0 * I * h * k2 * k);
    s.kn = -(-k * kn + h2 * q * k * kn + 2.0 * I * h * k * kn * kn);
    return s;
  });
}

void add(TwoWallSpectral::Mode& a, const TwoWallSpectral::Mode& b, double normal_sign = 1.0) {
  a.nn += b.nn, a.kk += b.kk, a.tt += b.tt, a.nk += normal_sign * b.nk, a.kn += normal_sign * b.kn;
}
}  // namespace

TwoWallSpectral::TwoWallSpectral(double W, double Ly, double Lz, const Options& opt) : W_(W), Ly_(Ly), Lz_(Lz) {
  require(W > 0 && Ly > 0 && Lz > 0, "TwoWallSpectral: the gap and the box must be positive");
  require(opt.tol > 0 && opt.tol < 1e-2, "TwoWallSpectral: the tolerance must lie in (0, 1e-2)");
  const double d = d_ = opt.min_image_distance > 0 ? opt.min_image_distance : 0.5 * std::min(Ly, Lz) - 2.2;
  require(d > 0, "TwoWallSpectral: the box is too small for cells of radius 1.1 to keep their images apart");
  const double L = std::log(1.0 / opt.tol);
  xi_ = std::sqrt(L + 1.5) / d;  // exp(-xi^2 d^2) times its prefactor within tol
  k_max_ = std::max(2.0 * xi_ * std::sqrt(L + 3.0), (L + 3.0) / W);
  const int my = int(std::floor(k_max_ * Ly / (2 * M_PI))), mz = int(std::floor(k_max_ * Lz / (2 * M_PI)));
  for (int a = -my; a <= my; ++a)
    for (int b = -mz; b <= mz; ++b) {
      const double ky = 2 * M_PI * a / Ly, kz = 2 * M_PI * b / Lz;
      if ((a != 0 || b != 0) && ky * ky + kz * kz <= k_max_ * k_max_) modes_.push_back({ky, kz});
    }
}

struct TwoWallSpectral::Quadrature : Nodes {
  using Nodes::Nodes;
};

std::shared_ptr<const TwoWallSpectral::Quadrature> TwoWallSpectral::quadrature(double k) const {
  return std::make_shared<const Quadrature>(k, xi_);
}

TwoWallSpectral::Mode TwoWallSpectral::screened_images(double k, double xt, double xs) const {
  return screened_images(*quadrature(k), k, xt, xs);
}

TwoWallSpectral::Mode TwoWallSpectral::screened_images(const Quadrature& nd, double k, double xt, double xs) const {
  Mode m = stokeslet_mode(nd, k, xt - xs);
  add(m, image_mode(nd, k, xs + 0.5 * W_, xt + 0.5 * W_));        // lower wall: normal +x
  add(m, image_mode(nd, k, 0.5 * W_ - xs, 0.5 * W_ - xt), -1.0);  // upper wall: normal -x
  return m;
}

TwoWallSpectral::Mode TwoWallSpectral::far_mode(double k, double xt, double xs) const {
  return far_mode(*quadrature(k), k, xt, xs);
}

TwoWallSpectral::Mode TwoWallSpectral::far_mode(const Quadrature& nd, double k, double xt, double xs) const {
  const double ht = xt + 0.5 * W_, hs = xs + 0.5 * W_;
  lm::Values v = lm::evaluate(lm::image_modes(k, hs, W_), ht, W_);
  lm::subtract(v, lm::wall_images(k, hs, ht, W_));
  Mode m{v.Wn, -I * v.Wk, I * v.Un, v.Uk, v.Tt};
  add(m, screened_images(nd, k, xt, xs));
  return m;
}

Eigen::Matrix3d TwoWallSpectral::far_tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y) const {
  // the transform depends on |k| only: one mode per distinct |k|
  std::vector<std::pair<double, Mode>> cache;
  auto mode_at = [&](double k) -> const Mode& {
    for (const auto& c : cache)
      if (std::abs(c.first - k) < 1e-12 * k) return c.second;
    cache.emplace_back(k, far_mode(k, x[0], y[0]));
    return cache.back().second;
  };
  Eigen::Matrix3cd sum = Eigen::Matrix3cd::Zero();
  const double ry = x[1] - y[1], rz = x[2] - y[2];
  for (const Wave& w : modes_) {
    const double k = std::hypot(w.ky, w.kz), cy = w.ky / k, cz = w.kz / k;
    const Mode& m = mode_at(k);
    const cd e = std::polar(1.0, w.ky * ry + w.kz * rz);
    const Eigen::Vector2d kh(cy, cz), th(-cz, cy);
    Eigen::Matrix3cd g = Eigen::Matrix3cd::Zero();
    g(0, 0) = m.nn;
    for (int a = 0; a < 2; ++a) {
      g(0, 1 + a) = m.nk * kh[a];
      g(1 + a, 0) = m.kn * kh[a];
      for (int b = 0; b < 2; ++b) g(1 + a, 1 + b) = m.kk * kh[a] * kh[b] + m.tt * th[a] * th[b];
    }
    sum += e * g;
  }
  const auto [nn0, tt0] = zero_mode(x[0], y[0]);
  Eigen::Matrix3d H = sum.real();
  H(0, 0) += nn0, H(1, 1) += tt0, H(2, 2) += tt0;
  return H / (Ly_ * Lz_);
}

// k = 0: the limit of the parts without the Hele-Shaw dipole's -2 pi A k^ k^ (the periodic-pressure
// convention), extrapolated in k^2 from k = c, 2c, 3c; the lateral block is isotropic (tt)
std::pair<double, double> TwoWallSpectral::zero_mode(double xt, double xs) const {
  const double c = 0.01;
  const Mode m1 = far_mode(c, xt, xs), m2 = far_mode(2 * c, xt, xs), m3 = far_mode(3 * c, xt, xs);
  return {1.5 * m1.nn.real() - 0.6 * m2.nn.real() + 0.1 * m3.nn.real(),
          1.5 * m1.tt.real() - 0.6 * m2.tt.real() + 0.1 * m3.tt.real()};
}

Eigen::Matrix3d TwoWallSpectral::smooth_tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y) const {
  return far_tensor(x, y) - stokeslet_far(x - y, xi_) - blake_image_far(x, y, -0.5 * W_, 1, xi_) -
         blake_image_far(x, y, 0.5 * W_, -1, xi_);
}

}  // namespace bics::kernels
