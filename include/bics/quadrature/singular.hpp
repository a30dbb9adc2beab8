#pragma once
// On-surface (singular) layer potentials by rotation (Graham & Sloan 2002; Veerapaneni et al. 2011).
//
// For a target x0 = x(theta0, phi0) the surface is reparametrized by y -> x(R y) with R = Rz(phi0)
// Ry(theta0), which puts the target at the north pole. In the rotated frame (t = cos theta) the
// integrand is g(t, phi)/(2 sin(theta/2)) with g smooth, and since 1/(2 sin(theta/2)) = sum_n P_n(t),
//   int F dOmega ~ sum_ij F_ij w_ij,   w_ij = lambda_i (2 pi/N) 2 sin(theta_i/2) sum_{n=0}^{q} P_n(t_i),
// on the rotated Gauss grid of order q (no node sits on the pole). The rotated fields (position,
// density, area element) come from LatitudeRotation, which serves all targets of one latitude
// with one FFT in m: O(q^2 p^2) per latitude, O(p^5) per surface for q ~ p.
//
// Only the free-space part of a kernel is singular; a kernel's regular remainder is integrated
// by the smooth rule (see VelocitySolver).
#include <memory>
#include <vector>

#include "bics/kernels/kernel.hpp"
#include "bics/sh/rotation.hpp"
#include "bics/surface/surface.hpp"

namespace bics::quadrature {

using kernels::Points;

class SingularQuadrature {
 public:
  /// Surfaces and densities of order p; rotated grid of order q >= p. Per-latitude rotation
  /// tables are kept while they fit in cache_bytes, else rebuilt on every call.
  SingularQuadrature(int p, int q, std::size_t cache_bytes = std::size_t(256) << 20);
  ~SingularQuadrature();

  int order() const { return p_; }
  int rotated_order() const { return quad_.order(); }

  /// (1/8 pi) int S(x_t, y) f(y) dA_y at every grid point x_t of the order-p grid.
  /// s: the surface on the grid of order p; f: density coefficients of order p.
  Points single_layer(const surface::Surface& s, const sh::ShVector& f) const;
  /// (1/8 pi) PV int T(y, x_t) : u(y) n(y) dA_y at every grid point of the order-p grid.
  Points double_layer(const surface::Surface& s, const sh::ShVector& u) const;

  /// The same at one arbitrary parameter point (theta, phi) of the surface with coefficients x,
  /// area element J (coefficients of order p) and density f: for near-singular evaluation.
  /// O(q^2 p^2) per point.
  Eigen::Vector3d single_layer_at(const sh::ShVector& x, const sh::ShCoeffs& J, const sh::ShVector& f, double theta,
                                  double phi) const;
  /// (1/8 pi) PV int T(y, x0) : u(y) N(y) dOmega_y at one parameter point; N = n J (order p).
  Eigen::Vector3d double_layer_at(const sh::ShVector& x, const sh::ShVector& N, const sh::ShVector& u, double theta,
                                  double phi) const;

  /// Rotated-frame weights of latitude i (per point of that latitude ring).
  double weight(int i) const { return wq_[i]; }

 private:
  template <class Body>
  void for_each_latitude(const std::vector<const sh::ShCoeffs*>& fields, Body&& body) const;
  const sh::LatitudeRotation& rotation(int lat) const;

  int p_;
  sh::ShTransform tp_;
  sh::ShGrid quad_;
  std::vector<double> wq_;
  std::size_t cache_bytes_;
  mutable std::vector<std::unique_ptr<sh::LatitudeRotation>> cache_;
  mutable std::unique_ptr<sh::LatitudeRotation> scratch_;
};

}  // namespace bics::quadrature
