#pragma once
// The spherical-harmonic grid of order p: p+1 Gauss-Legendre latitudes (t = cos theta)
// times 2p+2 uniform longitudes phi_k = 2 pi k/(2p+2). With 2p+2 longitudes every order
// m <= p, including sin(p phi), is resolved, and products of two band-limited fields of
// order p are integrated exactly.
#include <Eigen/Core>
#include <vector>

namespace bics::sh {

/// A scalar field on a grid: row i = latitude theta_i, column k = longitude phi_k.
using GridField = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class ShGrid {
 public:
  /// p >= 1. Throws bics::Error otherwise.
  explicit ShGrid(int p);

  int order() const { return p_; }
  int nlat() const { return p_ + 1; }
  int nlon() const { return 2 * p_ + 2; }
  int size() const { return nlat() * nlon(); }

  /// theta_i in (0, pi), increasing (so t_i = cos theta_i decreasing).
  double theta(int i) const { return theta_[i]; }
  double cos_theta(int i) const { return cost_[i]; }
  double sin_theta(int i) const { return sint_[i]; }
  double phi(int k) const;
  /// Gauss-Legendre weight of latitude i for integrals in t = cos theta (sums to 2).
  double gauss_weight(int i) const { return gw_[i]; }
  /// Weights w_ik with sum_ik w_ik f_ik = int f dOmega over the unit sphere.
  const GridField& weights() const { return w_; }

  /// A zero field of this grid's shape.
  GridField zeros() const { return GridField::Zero(nlat(), nlon()); }
  /// Samples f(theta, phi) at the grid points.
  template <class F>
  GridField sample(F&& f) const {
    GridField g(nlat(), nlon());
    for (int i = 0; i < nlat(); ++i)
      for (int k = 0; k < nlon(); ++k) g(i, k) = f(theta(i), phi(k));
    return g;
  }

 private:
  int p_;
  std::vector<double> theta_, cost_, sint_, gw_;
  GridField w_;
};

/// Gauss-Legendre nodes (ascending in t) and weights on [-1, 1], n >= 1, by Newton's method
/// on the three-term recurrence; accurate to a few ulp for n up to several hundred.
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

}  // namespace bics::sh
