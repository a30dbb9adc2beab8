#include "bics/quadrature/sources.hpp"

#include "bics/util/error.hpp"

namespace bics::quadrature {

Points to_points(const sh::GridVector& f) {
  Points p(f[0].size(), 3);
  for (int c = 0; c < 3; ++c)
    for (Eigen::Index j = 0; j < f[c].size(); ++j) p(j, c) = f[c](j);
  return p;
}

sh::GridVector to_grid(const Points& p, int nlat, int nlon) {
  require(p.rows() == Eigen::Index(nlat) * nlon, "to_grid: point count does not match the grid");
  sh::GridVector f{sh::GridField(nlat, nlon), sh::GridField(nlat, nlon), sh::GridField(nlat, nlon)};
  for (int c = 0; c < 3; ++c)
    for (Eigen::Index j = 0; j < p.rows(); ++j) f[c](j) = p(j, c);
  return f;
}

SurfaceSources surface_sources(const surface::Surface& s) {
  SurfaceSources src;
  src.x = to_points(s.position());
  src.n = to_points(s.normal());
  const sh::GridField w = s.grid().weights() * s.area_element();
  src.w = Eigen::Map<const Eigen::VectorXd>(w.data(), w.size());
  return src;
}

Points weighted(const Points& f, const Eigen::VectorXd& w) { return f.array().colwise() * w.array(); }

}  // namespace bics::quadrature
