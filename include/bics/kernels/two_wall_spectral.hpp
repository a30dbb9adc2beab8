#pragma once
// The smooth part of the laterally periodic two-wall kernel by an Ewald-type split (docs/walls.md,
// "A spectral smooth part"): with D = S + B_lower + B_upper (the Stokeslet and both walls' Blake
// images) and Hasimoto's split D = D^R + D^F (kernels/screened.hpp),
//   G_per(x, y) - D(x - y) = H(x, y) - D^F(x - y) + sum over the other images of D^R,
//   H = G_per - sum over all images of D^R,
// where y is the source's image nearest x. H is smooth and periodic; per lateral wavevector k its
// transform is H^(k) = R^(k) + D^F^(k), R^ = G_W^ - B^ the Liron-Mochon remainder (exact per k,
// kernels/liron_mochon.hpp) and D^F^ the screened singularities' transform (a quadrature across the
// gap); it decays like exp(-k W) and exp(-k^2/(4 xi^2)). The other images' D^R is below the
// tolerance when xi >= sqrt(ln(1/tol))/d, d the smallest distance to another image.
//
// This class evaluates H mode by mode for a given pair of points (a reference for the fast sum over
// many points, which is still to come); H^(0) follows the periodic-pressure convention.
#include <Eigen/Core>
#include <complex>
#include <vector>

namespace bics::kernels {

class TwoWallSpectral {
 public:
  struct Options {
    double tol = 1e-8;
    double min_image_distance = 0.0;  // d; 0: min(Ly, Lz)/2 - 2.2 (cells of radius 1.1 at most)
  };
  /// walls at x = -W/2 and W/2, box Ly x Lz in (y, z)
  TwoWallSpectral(double W, double Ly, double Lz, const Options& opt);

  /// A tensor's transform in the frame (global x, k-hat, t-hat): row velocity, column force.
  struct Mode {
    std::complex<double> nn, nk, kn, kk, tt;
  };
  /// D^F^(k): the screened Stokeslet and both walls' screened Blake images; heights x in (-W/2, W/2)
  Mode screened_images(double k, double xt, double xs) const;
  /// H^(k) = R^(k) + D^F^(k), k > 0
  Mode far_mode(double k, double xt, double xs) const;
  /// H(x, y) summed over the modes |k| <= k_max
  Eigen::Matrix3d far_tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y) const;
  /// G_per(x, y) - D(x - y): the periodic smooth part for a source y at its image nearest x
  Eigen::Matrix3d smooth_tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y) const;

  double xi() const { return xi_; }
  double k_max() const { return k_max_; }
  int modes() const { return int(modes_.size()); }

 private:
  double W_, Ly_, Lz_, xi_, k_max_;
  struct Wave {
    double ky, kz;
  };
  std::vector<Wave> modes_;  // k != 0 with |k| <= k_max
};

}  // namespace bics::kernels
