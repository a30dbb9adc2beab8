#include "bics/quadrature/singular.hpp"

#include <cmath>
#include <numbers>

#include "bics/util/error.hpp"
#include "bics/util/log.hpp"

namespace bics::quadrature {

SingularQuadrature::SingularQuadrature(int p, int q, std::size_t cache_bytes)
    : p_(p), tp_(p), quad_(q), cache_bytes_(cache_bytes) {
  require(q >= p, "singular quadrature: the rotated grid order q = " + std::to_string(q) +
                      " must be at least the surface order p = " + std::to_string(p));
  wq_.resize(quad_.nlat());
  const double dphi = 2.0 * std::numbers::pi / quad_.nlon();
  for (int i = 0; i < quad_.nlat(); ++i) {
    const double t = quad_.cos_theta(i);
    double s = 0.0, p0 = 1.0, p1 = t;  // sum_{n=0}^{q} P_n(t)
    s = p0 + (q >= 1 ? p1 : 0.0);
    for (int n = 2; n <= q; ++n) {
      const double pn = ((2.0 * n - 1.0) * t * p1 - (n - 1.0) * p0) / n;
      s += pn;
      p0 = p1;
      p1 = pn;
    }
    wq_[i] = quad_.gauss_weight(i) * dphi * 2.0 * std::sin(0.5 * quad_.theta(i)) * s;
  }
  const std::size_t per_lat = sizeof(double) * std::size_t(quad_.size()) * (sh::num_lm(p) + 2 * (p + 1));
  if (per_lat * std::size_t(tp_.grid().nlat()) <= cache_bytes_) cache_.resize(tp_.grid().nlat());
}

SingularQuadrature::~SingularQuadrature() = default;

const sh::LatitudeRotation& SingularQuadrature::rotation(int lat) const {
  const sh::ShGrid& g = tp_.grid();
  if (!cache_.empty()) {
    if (!cache_[lat]) cache_[lat] = std::make_unique<sh::LatitudeRotation>(quad_, p_, g.theta(lat), g.nlon());
    return *cache_[lat];
  }
  scratch_ = std::make_unique<sh::LatitudeRotation>(quad_, p_, g.theta(lat), g.nlon());
  return *scratch_;
}

template <class Body>
void SingularQuadrature::for_each_latitude(const std::vector<const sh::ShCoeffs*>& fields, Body&& body) const {
  const sh::ShGrid& g = tp_.grid();
  std::vector<std::vector<sh::GridField>> rotated(fields.size());
  for (int lat = 0; lat < g.nlat(); ++lat) {
    const sh::LatitudeRotation& rot = rotation(lat);
    {
      log::Scope scope(log::event("QuadRotation"));
      for (std::size_t f = 0; f < fields.size(); ++f) rot.values(*fields[f], rotated[f]);
    }
    log::Scope scope(log::event("QuadSingularSum"));
    for (int k = 0; k < g.nlon(); ++k) body(lat, k, rotated);
  }
}

Points SingularQuadrature::single_layer(const surface::Surface& s, const sh::ShVector& f) const {
  require(s.grid().order() == p_ && s.coefficients()[0].p == p_ && f[0].p == p_,
          "singular single layer: surface, grid and density must all be of order " + std::to_string(p_));
  const sh::ShCoeffs J = tp_.analyze(s.area_element());
  const sh::ShVector& x = s.coefficients();
  const std::vector<const sh::ShCoeffs*> fields = {&x[0], &x[1], &x[2], &f[0], &f[1], &f[2], &J};
  const int nq = quad_.size(), nlon_q = quad_.nlon();
  Points u(s.grid().size(), 3);
  Points y(nq, 3), q(nq, 3);
  for_each_latitude(fields, [&](int lat, int k, const std::vector<std::vector<sh::GridField>>& r) {
    for (int j = 0; j < nq; ++j) {
      const double w = r[6][k](j) * wq_[j / nlon_q];
      for (int c = 0; c < 3; ++c) {
        y(j, c) = r[c][k](j);
        q(j, c) = r[3 + c][k](j) * w;
      }
    }
    const int t = lat * s.grid().nlon() + k;
    const Eigen::Vector3d x0(s.position()[0](lat, k), s.position()[1](lat, k), s.position()[2](lat, k));
    u.row(t) = kernels::stokeslet_sum(x0, y, q).transpose() / (8.0 * std::numbers::pi);
  });
  return u;
}

Points SingularQuadrature::double_layer(const surface::Surface& s, const sh::ShVector& uc) const {
  require(s.grid().order() == p_ && s.coefficients()[0].p == p_ && uc[0].p == p_,
          "singular double layer: surface, grid and density must all be of order " + std::to_string(p_));
  // area-weighted normal N = n J, smooth on the parameter sphere and invariant under its rotations
  sh::GridVector N;
  for (int c = 0; c < 3; ++c) N[c] = s.normal()[c] * s.area_element();
  const sh::ShVector Nc = tp_.analyze(N);
  const sh::ShVector& x = s.coefficients();
  const std::vector<const sh::ShCoeffs*> fields = {&x[0], &x[1], &x[2], &uc[0], &uc[1], &uc[2], &Nc[0], &Nc[1], &Nc[2]};
  const int nq = quad_.size(), nlon_q = quad_.nlon();
  Points u(s.grid().size(), 3);
  Points y(nq, 3), m(nq, 3), n(nq, 3);
  for_each_latitude(fields, [&](int lat, int k, const std::vector<std::vector<sh::GridField>>& r) {
    for (int j = 0; j < nq; ++j) {
      const double w = wq_[j / nlon_q];
      for (int c = 0; c < 3; ++c) {
        y(j, c) = r[c][k](j);
        m(j, c) = r[3 + c][k](j) * w;
        n(j, c) = r[6 + c][k](j);
      }
    }
    const int t = lat * s.grid().nlon() + k;
    const Eigen::Vector3d x0(s.position()[0](lat, k), s.position()[1](lat, k), s.position()[2](lat, k));
    u.row(t) = kernels::stresslet_sum(x0, y, n, m).transpose() / (8.0 * std::numbers::pi);
  });
  return u;
}

namespace {
// Samples of the fields at the points R y of the rotated quadrature grid, R = pole_to(theta, phi).
std::vector<std::vector<double>> rotated_samples(const sh::ShGrid& quad, const std::vector<const sh::ShCoeffs*>& fields,
                                                 double theta, double phi) {
  const Eigen::Matrix3d R = sh::pole_to(theta, phi);
  std::vector<std::vector<double>> out(quad.size());
  for (int i = 0; i < quad.nlat(); ++i)
    for (int k = 0; k < quad.nlon(); ++k) {
      const Eigen::Vector3d y(quad.sin_theta(i) * std::cos(quad.phi(k)), quad.sin_theta(i) * std::sin(quad.phi(k)),
                              quad.cos_theta(i));
      double t, f;
      sh::to_spherical(R * y, t, f);
      sh::evaluate(fields, t, f, out[i * quad.nlon() + k]);
    }
  return out;
}
}  // namespace

Eigen::Vector3d SingularQuadrature::single_layer_at(const sh::ShVector& x, const sh::ShCoeffs& J, const sh::ShVector& f,
                                                    double theta, double phi) const {
  const auto r = rotated_samples(quad_, {&x[0], &x[1], &x[2], &f[0], &f[1], &f[2], &J}, theta, phi);
  std::vector<double> x0;
  sh::evaluate({&x[0], &x[1], &x[2]}, theta, phi, x0);
  Points y(quad_.size(), 3), q(quad_.size(), 3);
  for (int j = 0; j < quad_.size(); ++j) {
    const double w = r[j][6] * wq_[j / quad_.nlon()];
    for (int c = 0; c < 3; ++c) {
      y(j, c) = r[j][c];
      q(j, c) = r[j][3 + c] * w;
    }
  }
  return kernels::stokeslet_sum({x0[0], x0[1], x0[2]}, y, q) / (8.0 * std::numbers::pi);
}

Eigen::Vector3d SingularQuadrature::double_layer_at(const sh::ShVector& x, const sh::ShVector& N, const sh::ShVector& u,
                                                    double theta, double phi) const {
  const auto r = rotated_samples(quad_, {&x[0], &x[1], &x[2], &u[0], &u[1], &u[2], &N[0], &N[1], &N[2]}, theta, phi);
  std::vector<double> x0;
  sh::evaluate({&x[0], &x[1], &x[2]}, theta, phi, x0);
  Points y(quad_.size(), 3), m(quad_.size(), 3), n(quad_.size(), 3);
  for (int j = 0; j < quad_.size(); ++j) {
    const double w = wq_[j / quad_.nlon()];
    for (int c = 0; c < 3; ++c) {
      y(j, c) = r[j][c];
      m(j, c) = r[j][3 + c] * w;
      n(j, c) = r[j][6 + c];
    }
  }
  return kernels::stresslet_sum({x0[0], x0[1], x0[2]}, y, n, m) / (8.0 * std::numbers::pi);
}

}  // namespace bics::quadrature
