#pragma once
// Shape observables of one cell (docs/theory.md section 7).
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

/// Stresslet (Batchelor's sign, traceless, mu = 1) of a cell without viscosity contrast whose
/// membrane exerts the force density f on the fluid: S = -int sym((x - x_c) f) dA + (trace)/3 I,
/// so that the disturbance far away is u_i = -(3/8 pi) r_i r_j r_k S_jk/r^5 (docs/theory.md section 7;
/// the wall lift V = -9 S_xx/(64 pi h^2)). f on the grid of s.
Eigen::Matrix3d stresslet(const surface::Surface& s, const sh::GridVector& f);

}  // namespace bics::diagnostics
