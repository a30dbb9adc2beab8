#include "bics/surface/surface.hpp"

#include <cmath>
#include <numbers>

#include "bics/util/error.hpp"

namespace bics::surface {

namespace {
GridField dot(const GridVector& a, const GridVector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}  // namespace

Surface::Surface(const sh::ShTransform& tr, const sh::ShVector& x) : tr_(&tr), x_(x) {
  for (int c = 0; c < 3; ++c) {
    require(x[c].p <= tr.order(), "Surface: coefficients of order " + std::to_string(x[c].p) +
                                      " cannot be evaluated on a grid of order " + std::to_string(tr.order()));
    sh::GridDerivatives d = tr.synthesize_derivatives(x[c]);
    pos_[c] = std::move(d.f);
    xt_[c] = std::move(d.f_t);
    xp_[c] = std::move(d.f_p);
    xtt_[c] = std::move(d.f_tt);
    xtp_[c] = std::move(d.f_tp);
    xpp_[c] = std::move(d.f_pp);
  }
  E_ = dot(xt_, xt_);
  F_ = dot(xt_, xp_);
  G_ = dot(xp_, xp_);
  // cross product x_t x x_p
  GridVector c{xt_[1] * xp_[2] - xt_[2] * xp_[1], xt_[2] * xp_[0] - xt_[0] * xp_[2], xt_[0] * xp_[1] - xt_[1] * xp_[0]};
  const GridField W = dot(c, c).sqrt();
  W2_ = W * W;
  for (int k = 0; k < 3; ++k) n_[k] = c[k] / W;
  L_ = dot(xtt_, n_);
  M_ = dot(xtp_, n_);
  N_ = dot(xpp_, n_);
  H_ = (E_ * N_ - 2.0 * F_ * M_ + G_ * L_) / (2.0 * W2_);
  K_ = (L_ * N_ - M_ * M_) / W2_;
  const sh::ShGrid& g = tr.grid();
  J_.resize(g.nlat(), g.nlon());
  for (int i = 0; i < g.nlat(); ++i) J_.row(i) = W.row(i) / g.sin_theta(i);
}

double Surface::integrate(const GridField& f) const { return (grid().weights() * J_ * f).sum(); }

double Surface::area() const { return (grid().weights() * J_).sum(); }

double Surface::volume() const { return integrate(dot(pos_, n_)) / 3.0; }

Eigen::Vector3d Surface::centroid() const {
  const double V = volume();
  Eigen::Vector3d c;
  for (int k = 0; k < 3; ++k) c[k] = integrate(pos_[k] * pos_[k] * n_[k]) / (2.0 * V);
  return c;
}

double Surface::reduced_volume() const {
  return 3.0 * volume() / (4.0 * std::numbers::pi) * std::pow(area() / (4.0 * std::numbers::pi), -1.5);
}

Eigen::Matrix3d Surface::second_moment() const {
  // int_V y_i y_j dV = (1/5) int y_i y_j (y . n) dA with y = x - c
  const Eigen::Vector3d c = centroid();
  GridVector y;
  for (int k = 0; k < 3; ++k) y[k] = pos_[k] - c[k];
  const GridField yn = dot(y, n_);
  Eigen::Matrix3d S;
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) S(a, b) = S(b, a) = integrate(y[a] * y[b] * yn) / 5.0;
  return S;
}

Eigen::Matrix3d Surface::inertia_tensor() const {
  const Eigen::Matrix3d S = second_moment();
  return S.trace() * Eigen::Matrix3d::Identity() - S;
}

GridVector Surface::surface_gradient(const GridField& f) const {
  const sh::ShCoeffs fc = tr_->analyze(f);
  const GridField ft = tr_->synthesize(fc, sh::Deriv::Theta);
  const GridField fp = tr_->synthesize(fc, sh::Deriv::Phi);
  const GridField a = (G_ * ft - F_ * fp) / W2_;
  const GridField b = (E_ * fp - F_ * ft) / W2_;
  GridVector g;
  for (int k = 0; k < 3; ++k) g[k] = a * xt_[k] + b * xp_[k];
  return g;
}

GridField Surface::tensor_contract(const sh::GridDerivatives& d) const {
  // g^{ij} f_{,ij} W^2 = G f_tt - 2 F f_tp + E f_pp
  return G_ * d.f_tt - 2.0 * F_ * d.f_tp + E_ * d.f_pp;
}

GridField Surface::laplace_beltrami(const GridField& f) const {
  // Lap_s f = g^{ij} (f_{,ij} - Gamma^k_ij f_{,k}) = g^{ij} f_{,ij} - grad_s f . (g^{ij} x_{,ij})
  const sh::GridDerivatives d = tr_->synthesize_derivatives(tr_->analyze(f));
  const GridField a = (G_ * d.f_t - F_ * d.f_p) / W2_;
  const GridField b = (E_ * d.f_p - F_ * d.f_t) / W2_;
  GridField out = tensor_contract(d);
  for (int k = 0; k < 3; ++k) {
    const GridField gx = G_ * xtt_[k] - 2.0 * F_ * xtp_[k] + E_ * xpp_[k];
    out -= (a * xt_[k] + b * xp_[k]) * gx;
  }
  return out / W2_;
}

}  // namespace bics::surface
