#pragma once
// Off-surface layer potentials of one surface at arbitrary targets, accurate also close to it.
//
// Targets farther than delta from the surface (measured to its upsampled grid points) use the smooth
// rule on the upsampled grid. A closer target t is placed on the normal through its closest point
// x* (Newton, closest_point.hpp): the potential is evaluated on the surface at x* by the singular
// (rotated) rule and at x* + s_k n, s_k = delta (1 + (k-1)/2), k = 1..5, by the smooth rule, and the
// degree-5 polynomial through these six values along the normal is evaluated at t (Ying, Biros &
// Zorin 2006). The double layer uses its exterior limit at x*: PV + u(x*)/2.
#include <memory>

#include "bics/quadrature/singular.hpp"
#include "bics/quadrature/sources.hpp"
#include "bics/surface/closest_point.hpp"

namespace bics::quadrature {

class NearField {
 public:
  /// x: surface coefficients of order sq.order(); tq: the upsampled grid; delta: near-zone width.
  NearField(const SingularQuadrature& sq, const sh::ShTransform& tq, const sh::ShVector& x, double delta);

  /// (1/8 pi) int S(t, y) f(y) dA_y at the targets (f: coefficients of order p).
  Points single_layer(const sh::ShVector& f, const Points& targets) const;
  /// (1/8 pi) int T(y, t) : u(y) n(y) dA_y at targets outside the surface.
  Points double_layer(const sh::ShVector& u, const Points& targets) const;
  /// How many targets of the last call were in the near zone.
  int near_count() const { return near_; }
  double delta() const { return delta_; }

 private:
  template <class Smooth, class OnSurface>
  Points evaluate(const Points& targets, Smooth&& smooth, OnSurface&& on_surface) const;

  const SingularQuadrature& sq_;
  const sh::ShTransform& tq_;
  sh::ShVector x_, x_rot_, N_;
  sh::ShCoeffs J_;
  SurfaceSources src_;
  double delta_;
  mutable int near_ = 0;
};

/// Default near-zone width for a surface on the upsampled grid of order q: four times the mean
/// spacing sqrt(A/N) of its grid points.
double default_near_zone(const surface::Surface& s_q);

}  // namespace bics::quadrature
