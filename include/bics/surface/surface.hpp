#pragma once
// Geometry of a closed surface x(theta, phi) given by spherical-harmonic coefficients of its
// three coordinates. Everything is evaluated pointwise on the grid of an ShTransform (which may
// be of higher order than the coefficients: upsampling for quadrature and anti-aliasing).
//
// Conventions (docs/method-sh-surfaces.md):
//   n = (x_theta x x_phi)/|x_theta x x_phi|, outward for the standard parametrization;
//   first fundamental form E = x_t.x_t, F = x_t.x_p, G = x_p.x_p, W = sqrt(EG - F^2);
//   second fundamental form L = x_tt.n, M = x_tp.n, N = x_pp.n;
//   mean curvature H = (E N - 2 F M + G L)/(2 W^2), so H = -1/a on a sphere of radius a
//   (H = -div_s(n)/2, and Lap_s x = 2 H n); Gaussian curvature K = (L N - M^2)/W^2.
//   Area element dA = J dOmega with J = W/sin(theta), smooth on the sphere.
#include <Eigen/Core>
#include <Eigen/Dense>

#include "bics/sh/transform.hpp"

namespace bics::surface {

using sh::GridField;
using sh::GridVector;

class Surface {
 public:
  /// Geometry of the surface with coordinates x on tr's grid. tr must outlive the Surface;
  /// x's order must not exceed tr's order (zero-padded when smaller).
  Surface(const sh::ShTransform& tr, const sh::ShVector& x);

  const sh::ShTransform& transform() const { return *tr_; }
  const sh::ShGrid& grid() const { return tr_->grid(); }
  const sh::ShVector& coefficients() const { return x_; }

  const GridVector& position() const { return pos_; }
  const GridVector& x_theta() const { return xt_; }
  const GridVector& x_phi() const { return xp_; }
  const GridVector& normal() const { return n_; }
  const GridField& E() const { return E_; }
  const GridField& F() const { return F_; }
  const GridField& G() const { return G_; }
  const GridField& L() const { return L_; }
  const GridField& M() const { return M_; }
  const GridField& N() const { return N_; }
  /// Area element per unit solid angle, J = W/sin(theta).
  const GridField& area_element() const { return J_; }
  const GridField& mean_curvature() const { return H_; }
  const GridField& gaussian_curvature() const { return K_; }

  /// Surface gradient of a scalar field sampled on the grid (analyzed spectrally).
  GridVector surface_gradient(const GridField& f) const;
  /// Laplace-Beltrami operator of a scalar field sampled on the grid.
  GridField laplace_beltrami(const GridField& f) const;

  /// int f dA over the surface.
  double integrate(const GridField& f) const;
  double area() const;
  double volume() const;
  Eigen::Vector3d centroid() const;
  /// Reduced volume nu = (3V/4pi)(A/4pi)^(-3/2).
  double reduced_volume() const;
  /// Second moment int (x-c)(x-c)^T dV of the enclosed volume about the centroid.
  Eigen::Matrix3d second_moment() const;
  /// Inertia tensor (unit density) of the enclosed volume about its centroid.
  Eigen::Matrix3d inertia_tensor() const;

 private:
  GridField tensor_contract(const sh::GridDerivatives& f) const;

  const sh::ShTransform* tr_;
  sh::ShVector x_;
  GridVector pos_, xt_, xp_, xtt_, xtp_, xpp_, n_;
  GridField E_, F_, G_, W2_, L_, M_, N_, J_, H_, K_;
};

}  // namespace bics::surface
