#pragma once
// Hasimoto's split of the Stokeslet and of Blake's image system: D = D^R + D^F, with D^F the flow of
// the same singularities smeared by Hasimoto's screening function, whose Fourier transform is
// (1 + k^2/(4 xi^2)) exp(-k^2/(4 xi^2)) (Hasimoto 1959), so that D^F is smooth everywhere (its
// transform decays like a Gaussian) and D^R = D - D^F decays like exp(-xi^2 r^2). Every part is a
// constant-coefficient differential operator applied to the biharmonic potential |r| (S_ij =
// delta_ij lap|r| - d_i d_j |r|, 1/r = lap|r|/2); the far part applies the same operator to the
// screened potential chi(r) = r erf(xi r) + exp(-xi^2 r^2)/(xi sqrt(pi)). These are the pieces of
// an Ewald-type evaluation of the two-wall kernel (docs/walls.md, "A spectral smooth part"):
// D^R summed directly where it is not negligible, the rest per lateral wavenumber.
#include <Eigen/Core>
#include <cstddef>

namespace bics::kernels {

/// The radial coefficients of chi and of psi = lap chi that the tensors are built from, smooth
/// and even in r (series below xi r = 0.5): grad f = c1 r, Hess f = c1 I + c2 r r^T, third
/// derivatives c2 (sym. delta r) + c3 r r r, for f = chi (c1chi, c2chi, c3chi) and f = psi.
struct ScreenedRadial {
  double c1chi, c2chi, c3chi, psi, c1psi, c2psi;
};
ScreenedRadial hasimoto_radial(double r, double xi);

/// u += sum_j D^F(x, y_j) q_j over n sources, D^F the far part of the Stokeslet and of both walls'
/// Blake images (walls at x_0 = -W/2 and W/2, stokeslet_far plus blake_image_far of each wall):
/// the sum over the near image that TwoWallSpectralSum subtracts. Sources and densities by
/// component (y[c][j], q[c][j]); the radial coefficients from a table in lanes (five combinations
/// in one Horner step): about 37 ns per pair, against 150 ns with the coefficients one by one
/// (docs/performance.md).
void add_two_wall_far(const double x[3], const double* const y[3], const double* const q[3], std::size_t n, double W,
                      double xi, double u[3]);

/// The far part S^F of the free-space Stokeslet (u = S F/(8 pi mu)) at separation r = x - y:
/// delta_ij (psi - c1chi) - c2chi r_i r_j; at r = 0 it is 4 xi/sqrt(pi) I.
Eigen::Matrix3d stokeslet_far(const Eigen::Vector3d& r, double xi);

/// The far part of the image part of Blake's one-wall kernel (blake_tensor(x, y, wall_x, side,
/// true), the Stokeslet's image alone): the image singularities at the mirror point, smeared.
Eigen::Matrix3d blake_image_far(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double wall_x, int side, double xi);

}  // namespace bics::kernels
