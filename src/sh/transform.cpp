#include "bics/sh/transform.hpp"

#include <fftw3.h>

#include <cmath>
#include <numbers>

#include "bics/util/error.hpp"
#include "bics/util/fftw.hpp"

namespace bics::sh {

struct ShTransform::Fft : util::FftwPair {};

ShTransform::ShTransform(int p) : grid_(p), nhalf_(grid_.nlon() / 2 + 1), fft_(std::make_unique<Fft>()) {
  const int nlat = grid_.nlat(), nlon = grid_.nlon();
  P_.resize(p + 1);
  dP_.resize(p + 1);
  d2P_.resize(p + 1);
  for (int m = 0; m <= p; ++m) {
    P_[m].resize(nlat, p + 1 - m);
    dP_[m].resize(nlat, p + 1 - m);
    d2P_[m].resize(nlat, p + 1 - m);
  }
  std::vector<double> v, d1, d2;
  for (int i = 0; i < nlat; ++i) {
    legendre_table(p, grid_.theta(i), v, &d1, &d2);
    for (int m = 0; m <= p; ++m)
      for (int l = m; l <= p; ++l) {
        P_[m](i, l - m) = v[lm_index(p, l, m)];
        dP_[m](i, l - m) = d1[lm_index(p, l, m)];
        d2P_[m](i, l - m) = d2[lm_index(p, l, m)];
      }
  }
  fft_->real = fftw_alloc_real(std::size_t(nlat) * nlon);
  fft_->half = fftw_alloc_complex(std::size_t(nlat) * nhalf_);
  int n[1] = {nlon};
  fft_->r2c =
      fftw_plan_many_dft_r2c(1, n, nlat, fft_->real, nullptr, 1, nlon, fft_->half, nullptr, 1, nhalf_, FFTW_ESTIMATE);
  fft_->c2r =
      fftw_plan_many_dft_c2r(1, n, nlat, fft_->half, nullptr, 1, nhalf_, fft_->real, nullptr, 1, nlon, FFTW_ESTIMATE);
  require(fft_->r2c && fft_->c2r, "FFTW could not make a plan for order " + std::to_string(p));
}

ShTransform::~ShTransform() = default;

ShCoeffs ShTransform::analyze(const GridField& f) const {
  const int p = order(), nlat = grid_.nlat(), nlon = grid_.nlon();
  require(f.rows() == nlat && f.cols() == nlon, "analyze: field is not on the grid of order " + std::to_string(p));
  std::copy(f.data(), f.data() + f.size(), fft_->real);
  fftw_execute(fft_->r2c);
  ShCoeffs out(p);
  const double dphi = 2.0 * std::numbers::pi / nlon;
  Eigen::Matrix<double, 2, Eigen::Dynamic> B(2, nlat);
  for (int m = 0; m <= p; ++m) {
    for (int i = 0; i < nlat; ++i) {
      const double w = grid_.gauss_weight(i) * dphi;
      B(0, i) = w * fft_->half[std::size_t(i) * nhalf_ + m][0];
      B(1, i) = w * fft_->half[std::size_t(i) * nhalf_ + m][1];
    }
    const int n = p + 1 - m;
    Eigen::Map<Eigen::Matrix<double, 2, Eigen::Dynamic>> dst(
        reinterpret_cast<double*>(out.c.data() + lm_index(p, m, m)), 2, n);
    dst.noalias() = B * P_[m];
  }
  // m = 0 coefficients of a real field are real; drop round-off in the imaginary part
  for (int l = 0; l <= p; ++l) out(l, 0).imag(0.0);
  return out;
}

GridField ShTransform::d_phi(const GridField& f) const {
  const int nlat = grid_.nlat(), nlon = grid_.nlon();
  require(f.rows() == nlat && f.cols() == nlon, "d_phi: field is not on the grid of order " + std::to_string(order()));
  std::copy(f.data(), f.data() + f.size(), fft_->real);
  fftw_execute(fft_->r2c);
  std::vector<std::complex<double>> G(std::size_t(nlat) * nhalf_);
  for (std::size_t j = 0; j < G.size(); ++j) G[j] = {fft_->half[j][0] / nlon, fft_->half[j][1] / nlon};
  return fourier_synthesis(G, 1);
}

ShVector ShTransform::analyze(const GridVector& f) const { return {analyze(f[0]), analyze(f[1]), analyze(f[2])}; }

void ShTransform::legendre_sum(const std::vector<Eigen::MatrixXd>& T, const ShCoeffs& c,
                               std::vector<std::complex<double>>& G) const {
  const int p = order(), pc = c.p, nlat = grid_.nlat();
  require(pc <= p, "synthesize: coefficients of order " + std::to_string(pc) + " on a grid of order " +
                       std::to_string(p) + "; resample them first");
  G.assign(std::size_t(nlat) * nhalf_, {0.0, 0.0});
  Eigen::Matrix<double, 2, Eigen::Dynamic> S(2, nlat);
  for (int m = 0; m <= pc; ++m) {
    const int n = pc + 1 - m;
    Eigen::Map<const Eigen::Matrix<double, 2, Eigen::Dynamic>> src(
        reinterpret_cast<const double*>(c.c.data() + lm_index(pc, m, m)), 2, n);
    S.noalias() = src * T[m].leftCols(n).transpose();
    for (int i = 0; i < nlat; ++i) G[std::size_t(i) * nhalf_ + m] = {S(0, i), S(1, i)};
  }
}

GridField ShTransform::fourier_synthesis(const std::vector<std::complex<double>>& G, int phi_power) const {
  const int nlat = grid_.nlat(), nlon = grid_.nlon(), p = order();
  for (int i = 0; i < nlat; ++i)
    for (int m = 0; m < nhalf_; ++m) {
      std::complex<double> g = (m <= p) ? G[std::size_t(i) * nhalf_ + m] : 0.0;
      if (phi_power == 1) g *= std::complex<double>(0.0, m);
      if (phi_power == 2) g *= -double(m) * m;
      if (m == 0) g.imag(0.0);
      fft_->half[std::size_t(i) * nhalf_ + m][0] = g.real();
      fft_->half[std::size_t(i) * nhalf_ + m][1] = g.imag();
    }
  fftw_execute(fft_->c2r);
  GridField f(nlat, nlon);
  std::copy(fft_->real, fft_->real + f.size(), f.data());
  return f;
}

GridField ShTransform::synthesize(const ShCoeffs& c, Deriv d) const {
  std::vector<std::complex<double>> G;
  switch (d) {
    case Deriv::None:
      legendre_sum(P_, c, G);
      return fourier_synthesis(G, 0);
    case Deriv::Theta:
      legendre_sum(dP_, c, G);
      return fourier_synthesis(G, 0);
    case Deriv::Phi:
      legendre_sum(P_, c, G);
      return fourier_synthesis(G, 1);
    case Deriv::ThetaTheta:
      legendre_sum(d2P_, c, G);
      return fourier_synthesis(G, 0);
    case Deriv::ThetaPhi:
      legendre_sum(dP_, c, G);
      return fourier_synthesis(G, 1);
    case Deriv::PhiPhi:
      legendre_sum(P_, c, G);
      return fourier_synthesis(G, 2);
  }
  throw Error("synthesize: unknown derivative");
}

GridVector ShTransform::synthesize(const ShVector& c, Deriv d) const {
  return {synthesize(c[0], d), synthesize(c[1], d), synthesize(c[2], d)};
}

GridDerivatives ShTransform::synthesize_derivatives(const ShCoeffs& c) const {
  GridDerivatives out;
  std::vector<std::complex<double>> G;
  legendre_sum(P_, c, G);
  out.f = fourier_synthesis(G, 0);
  out.f_p = fourier_synthesis(G, 1);
  out.f_pp = fourier_synthesis(G, 2);
  legendre_sum(dP_, c, G);
  out.f_t = fourier_synthesis(G, 0);
  out.f_tp = fourier_synthesis(G, 1);
  legendre_sum(d2P_, c, G);
  out.f_tt = fourier_synthesis(G, 0);
  return out;
}

double evaluate(const ShCoeffs& c, double theta, double phi) {
  std::vector<double> P;
  legendre_table(c.p, theta, P);
  double f = 0.0;
  for (int m = 0; m <= c.p; ++m) {
    std::complex<double> s = 0.0;
    for (int l = m; l <= c.p; ++l) s += c(l, m) * P[lm_index(c.p, l, m)];
    const std::complex<double> e = std::polar(1.0, m * phi);
    f += (m == 0 ? 1.0 : 2.0) * (s * e).real();
  }
  return f;
}

Eigen::Vector3d evaluate(const ShVector& c, double theta, double phi) {
  return {evaluate(c[0], theta, phi), evaluate(c[1], theta, phi), evaluate(c[2], theta, phi)};
}

void evaluate(const std::vector<const ShCoeffs*>& fields, double theta, double phi, std::vector<double>& out) {
  out.assign(fields.size(), 0.0);
  if (fields.empty()) return;
  const int p = fields[0]->p;
  for (const ShCoeffs* f : fields) require(f->p == p, "evaluate: all fields must have one order");
  std::vector<double> P;
  legendre_table(p, theta, P);
  for (int m = 0; m <= p; ++m) {
    const std::complex<double> e = std::polar(m == 0 ? 1.0 : 2.0, m * phi);
    const int j0 = lm_index(p, m, m), n = p + 1 - m;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::complex<double>* c = fields[k]->c.data() + j0;
      std::complex<double> s = 0.0;
      for (int j = 0; j < n; ++j) s += c[j] * P[j0 + j];
      out[k] += (s * e).real();
    }
  }
}

PointDerivatives evaluate_derivatives(const ShVector& c, double theta, double phi) {
  const int p = c[0].p;
  std::vector<double> P, dP, d2P;
  legendre_table(p, theta, P, &dP, &d2P);
  PointDerivatives d;
  d.x = d.x_t = d.x_p = d.x_tt = d.x_tp = d.x_pp = Eigen::Vector3d::Zero();
  for (int m = 0; m <= p; ++m) {
    const std::complex<double> e = std::polar(m == 0 ? 1.0 : 2.0, m * phi), im(0.0, m);
    for (int k = 0; k < 3; ++k) {
      std::complex<double> s0 = 0.0, s1 = 0.0, s2 = 0.0;
      for (int l = m; l <= p; ++l) {
        const int j = lm_index(p, l, m);
        s0 += c[k].c[j] * P[j];
        s1 += c[k].c[j] * dP[j];
        s2 += c[k].c[j] * d2P[j];
      }
      d.x[k] += (s0 * e).real();
      d.x_t[k] += (s1 * e).real();
      d.x_tt[k] += (s2 * e).real();
      d.x_p[k] += (im * s0 * e).real();
      d.x_tp[k] += (im * s1 * e).real();
      d.x_pp[k] += (im * im * s0 * e).real();
    }
  }
  return d;
}

void to_spherical(const Eigen::Vector3d& v, double& theta, double& phi) {
  const double rho = std::hypot(v.x(), v.y());
  theta = std::atan2(rho, v.z());
  phi = std::atan2(v.y(), v.x());
  if (phi < 0.0) phi += 2.0 * std::numbers::pi;
}

}  // namespace bics::sh
