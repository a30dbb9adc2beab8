#include "bics/sh/rotation.hpp"

#include <fftw3.h>

#include <cmath>
#include <numbers>

#include "bics/util/error.hpp"

namespace bics::sh {

Eigen::Matrix3d pole_to(double theta0, double phi0) {
  const double ct = std::cos(theta0), st = std::sin(theta0), cp = std::cos(phi0), sp = std::sin(phi0);
  Eigen::Matrix3d Ry, Rz;
  Ry << ct, 0, st, 0, 1, 0, -st, 0, ct;
  Rz << cp, -sp, 0, sp, cp, 0, 0, 0, 1;
  return Rz * Ry;
}

namespace {
Eigen::Vector3d unit(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}
}  // namespace

ShCoeffs rotate(const ShTransform& tr, const ShCoeffs& f, const Eigen::Matrix3d& R) {
  require(f.p <= tr.order(), "rotate: the field's order exceeds the transform's order");
  const ShGrid& g = tr.grid();
  GridField samples(g.nlat(), g.nlon());
  for (int i = 0; i < g.nlat(); ++i)
    for (int k = 0; k < g.nlon(); ++k) {
      double th, ph;
      to_spherical(R * unit(g.theta(i), g.phi(k)), th, ph);
      samples(i, k) = evaluate(f, th, ph);
    }
  return tr.analyze(samples).resized(f.p);
}

ShVector rotate(const ShTransform& tr, const ShVector& f, const Eigen::Matrix3d& R) {
  return {rotate(tr, f[0], R), rotate(tr, f[1], R), rotate(tr, f[2], R)};
}

struct LatitudeRotation::Fft {
  fftw_complex* half = nullptr;
  double* real = nullptr;
  fftw_plan c2r = nullptr;
  ~Fft() {
    if (c2r) fftw_destroy_plan(c2r);
    fftw_free(half);
    fftw_free(real);
  }
};

LatitudeRotation::LatitudeRotation(const ShGrid& quad, int pf, double theta0, int ntargets)
    : quad_(quad),
      pf_(pf),
      ntargets_(ntargets),
      nhalf_(ntargets / 2 + 1),
      theta0_(theta0),
      fft_(std::make_unique<Fft>()) {
  require(pf >= 0 && ntargets >= 2 * pf + 1,
          "LatitudeRotation: need at least 2p+1 targets per latitude for fields of order p");
  const int npts = quad.size();
  P_.resize(npts, num_lm(pf));
  phase_.resize(npts, pf + 1);
  const Eigen::Matrix3d Ry = pole_to(theta0, 0.0);
  std::vector<double> v;
  for (int i = 0; i < quad.nlat(); ++i)
    for (int k = 0; k < quad.nlon(); ++k) {
      const int q = i * quad.nlon() + k;
      double th, ph;
      to_spherical(Ry * unit(quad.theta(i), quad.phi(k)), th, ph);
      legendre_table(pf, th, v);
      for (int j = 0; j < num_lm(pf); ++j) P_(q, j) = v[j];
      for (int m = 0; m <= pf; ++m) phase_(q, m) = std::polar(1.0, m * ph);
    }
  fft_->half = fftw_alloc_complex(std::size_t(npts) * nhalf_);
  fft_->real = fftw_alloc_real(std::size_t(npts) * ntargets);
  int n[1] = {ntargets};
  // input: point q's half spectrum contiguous; output: target j, point q at j*npts + q
  fft_->c2r =
      fftw_plan_many_dft_c2r(1, n, npts, fft_->half, nullptr, 1, nhalf_, fft_->real, nullptr, npts, 1, FFTW_ESTIMATE);
  require(fft_->c2r != nullptr, "LatitudeRotation: FFTW could not make a plan");
}

LatitudeRotation::~LatitudeRotation() = default;

void LatitudeRotation::values(const ShCoeffs& f, std::vector<GridField>& g) const {
  require(f.p == pf_, "LatitudeRotation: the field's order differs from the precomputed order");
  const int npts = quad_.size();
  std::fill(reinterpret_cast<double*>(fft_->half), reinterpret_cast<double*>(fft_->half + std::size_t(npts) * nhalf_),
            0.0);
  for (int m = 0; m <= pf_; ++m) {
    const int n = pf_ + 1 - m;
    const Eigen::VectorXcd s = P_.middleCols(lm_index(pf_, m, m), n) * f.c.segment(lm_index(pf_, m, m), n);
    for (int q = 0; q < npts; ++q) {
      std::complex<double> a = s[q] * phase_(q, m);
      if (m == 0) a.imag(0.0);
      fft_->half[std::size_t(q) * nhalf_ + m][0] = a.real();
      fft_->half[std::size_t(q) * nhalf_ + m][1] = a.imag();
    }
  }
  fftw_execute(fft_->c2r);
  g.resize(ntargets_);
  for (int j = 0; j < ntargets_; ++j) {
    g[j].resize(quad_.nlat(), quad_.nlon());
    std::copy(fft_->real + std::size_t(j) * npts, fft_->real + std::size_t(j + 1) * npts, g[j].data());
  }
}

}  // namespace bics::sh
