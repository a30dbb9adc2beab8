#pragma once
// A surface discretized for the smooth quadrature rule: its grid points, unit normals and
// weights w = (grid weight) x (area element), so that int g dA ~ sum_s g(y_s) w_s.
#include <Eigen/Core>

#include "bics/kernels/kernel.hpp"
#include "bics/surface/surface.hpp"

namespace bics::quadrature {

using kernels::Points;

struct SurfaceSources {
  Points x, n;
  Eigen::VectorXd w;
};

/// The grid of s (typically upsampled) as quadrature sources.
SurfaceSources surface_sources(const surface::Surface& s);

/// Grid vector field -> one row per grid point (row-major grid order), and back.
Points to_points(const sh::GridVector& f);
sh::GridVector to_grid(const Points& p, int nlat, int nlon);

/// Point forces q_s = f(y_s) w_s of a density sampled on the sources' grid.
Points weighted(const Points& f, const Eigen::VectorXd& w);

}  // namespace bics::quadrature
