#pragma once
// Shape observables of one cell (physics.md section 8).
#include <Eigen/Core>

#include "bics/surface/surface.hpp"

namespace bics::diagnostics {

/// Taylor deformation in the shear (x-z) plane from the equivalent ellipsoid of the volume's second
/// moment: semi-axes L >= B = sqrt(5 mu/V) of the x-z block's eigenvalues mu, D = (L - B)/(L + B),
/// angle of the long axis from the flow direction z towards the gradient direction x (radians,
/// in (-pi/2, pi/2]; pi/4 for a weakly deformed drop in u = x e_z).
struct TaylorDeformation {
  double D, angle, L, B;
};
TaylorDeformation taylor_deformation(const surface::Surface& s);

}  // namespace bics::diagnostics
