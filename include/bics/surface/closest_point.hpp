#pragma once
// The point of a spherical-harmonic surface closest to a given point in space.
#include <Eigen/Core>

#include "bics/sh/coeffs.hpp"

namespace bics::surface {

struct ClosestPoint {
  double theta, phi;     // parameters of the closest point
  Eigen::Vector3d x, n;  // the point and the unit outward normal there
  double distance;       // signed: > 0 outside (along n), < 0 inside
  bool converged;
};

/// Newton's method on |x(theta, phi) - t|^2 from the initial parameters (theta0, phi0), e.g. the
/// nearest grid point. Within 0.6 rad of a pole the search runs on the surface reparametrized by a
/// quarter turn about y, where the parametrization is regular. rotated: the coefficients of
/// x(Ry(pi/2) y), order of x (see rotate_for_closest_point); computed on demand when null.
ClosestPoint closest_point(const sh::ShVector& x, const Eigen::Vector3d& t, double theta0, double phi0,
                           const sh::ShVector* rotated = nullptr);

/// The smallest signed distance from surface a to surface b: the gap between two cells (< 0: a
/// reaches into b). a is sampled on the grid of order q (a[0].p or more: fine enough to land
/// in the basin of the closest pair of points), the best sample refined by a pattern search
/// over a's parameters to about 1e-12.
/// shift: a is taken moved by it (a periodic image).
double min_signed_distance(const sh::ShVector& a, const sh::ShVector& b, int q,
                           const Eigen::Vector3d& shift = Eigen::Vector3d::Zero());

/// The largest value of the coordinate `axis` (0, 1, 2) over the surface x, or with sign -1 minus
/// the smallest: sampled on the grid of order q, the best sample refined by a pattern search over
/// the parameters (in the quarter-turned frame near the poles) to about 1e-12. The exact extent
/// of a cell across the gap, where the grid points alone can miss the extreme by O(1/q^2).
double extreme_coordinate(const sh::ShVector& x, int axis, int sign, int q);

/// The coefficients of x(Ry(pi/2) y) used by closest_point near the poles.
sh::ShVector rotate_for_closest_point(const sh::ShVector& x);

}  // namespace bics::surface
