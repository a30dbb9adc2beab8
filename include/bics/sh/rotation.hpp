#pragma once
// Rotation of spherical-harmonic expansions: g(y) = f(R y).
//
// The singular quadrature puts each target point x0 = (theta0, phi0) at the north pole:
// with R = Rz(phi0) Ry(theta0) (which maps the north pole to x0), g = f o R has g(pole) = f(x0).
// Degree-l harmonics rotate into degree-l harmonics, so g is band-limited with f and its
// coefficients follow exactly from samples on the grid.
//
// Targets on one latitude theta0 share their rotated grid up to a shift phi0 in longitude.
// LatitudeRotation precomputes, for one theta0, the Legendre values at the rotated quadrature
// points; the values of f o R_j for all n targets phi_j = 2 pi j/n then come from one FFT in m:
//   f(R_j y) = Re[ A_0(y) + 2 sum_{m>=1} A_m(y) e^{i m phi_j} ],
//   A_m(y)   = e^{i m phi'(y)} sum_l F_lm Pbar_lm(cos theta'(y)),  (theta', phi') = angles of Ry(theta0) y.
// Cost per latitude O(q^2 p^2) for a quadrature grid of order q; O(p^5) per surface when q ~ p.
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <vector>

#include "bics/sh/transform.hpp"

namespace bics::sh {

/// Rotation about z by phi0 after rotation about y by theta0: maps the north pole to (theta0, phi0).
Eigen::Matrix3d pole_to(double theta0, double phi0);

/// Coefficients of g(y) = f(R y) on the transform's order (f.p <= order). O(p^4).
ShCoeffs rotate(const ShTransform& tr, const ShCoeffs& f, const Eigen::Matrix3d& R);
ShVector rotate(const ShTransform& tr, const ShVector& f, const Eigen::Matrix3d& R);

class LatitudeRotation {
 public:
  /// quad: the grid on which the rotated fields are sampled; pf: order of the fields to be
  /// rotated; theta0: latitude of the targets; ntargets: targets phi_j = 2 pi j/ntargets,
  /// ntargets >= 2 pf + 1.
  LatitudeRotation(const ShGrid& quad, int pf, double theta0, int ntargets);
  ~LatitudeRotation();
  LatitudeRotation(const LatitudeRotation&) = delete;
  LatitudeRotation& operator=(const LatitudeRotation&) = delete;

  int targets() const { return ntargets_; }
  double theta0() const { return theta0_; }
  /// g[j] = f o R_j sampled on the quadrature grid, for j = 0 .. targets()-1.
  void values(const ShCoeffs& f, std::vector<GridField>& g) const;

 private:
  const ShGrid& quad_;
  int pf_, ntargets_, nhalf_;
  double theta0_;
  Eigen::MatrixXd P_;       // (quad points) x num_lm(pf): Pbar_lm(cos theta')
  Eigen::MatrixXcd phase_;  // (quad points) x (pf+1): e^{i m phi'}
  struct Fft;
  std::unique_ptr<Fft> fft_;
};

}  // namespace bics::sh
