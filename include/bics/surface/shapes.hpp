#pragma once
// Standard shapes as spherical-harmonic coefficients of order p, in a canonical frame with the
// symmetry axis (if any) along z. Lengths: see each function; the cell reference shapes are
// scaled to unit area radius, R = sqrt(A/4pi) = 1, the length unit of bics (docs/units).
#include <Eigen/Core>
#include <functional>

#include "bics/sh/coeffs.hpp"

namespace bics::surface::shapes {

/// Coefficients of x(theta, phi) sampled on the grid of order p (exact if x is band-limited to p;
/// otherwise the Gauss-grid projection, spectrally accurate for smooth x).
sh::ShVector from_function(int p, const std::function<Eigen::Vector3d(double theta, double phi)>& x);

/// x -> A x + b applied to every point of the surface (rotation, scaling, translation).
sh::ShVector transformed(const sh::ShVector& x, const Eigen::Matrix3d& A, const Eigen::Vector3d& b);

/// The surface y = map(x) for every point x of the given surface, at the same order
/// (sampled on its grid and analyzed: exact when the result is band-limited).
sh::ShVector mapped(const sh::ShVector& x, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& map);

/// A fixed smooth (not band-limited) test deformation of amplitude a, used by the accuracy
/// studies and tests: x -> x + a (sin(1.3 y + 0.2) + 0.8 x, cos(0.7 x) - 1 - 0.4 y, sin(x + y)).
sh::ShVector smoothly_deformed(const sh::ShVector& x, double a);

sh::ShVector sphere(int p, double radius = 1.0, const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

/// Ellipsoid with semi-axes a, b, c along x, y, z, parametrized as (a sin t cos f, b sin t sin f, c cos t):
/// band-limited (degree 1), so exact for any p >= 1.
sh::ShVector ellipsoid(int p, double a, double b, double c);

/// The same ellipsoid parametrized radially, x = r(theta, phi) u(theta, phi): not band-limited,
/// the representation error decays spectrally in p (a harder test of the geometry).
sh::ShVector ellipsoid_radial(int p, double a, double b, double c);

/// Evans-Fung (1972) biconcave meridian with major radius 1, thickness multiplied by h:
///   r = sin t, z = (h/2) cos t (c0 + c2 sin^2 t + c4 sin^4 t),
///   c0 = 0.81/3.91, c2 = 7.83/3.91, c4 = -4.39/3.91 (the published lengths in um over D/2 = 3.91 um).
/// Band-limited (degree 5): exact for p >= 5.
sh::ShVector evans_fung(int p, double h = 1.0);

/// Reduced volume of the Evans-Fung shape with thickness factor h (axisymmetric 1D quadrature,
/// independent of the SH geometry).
double evans_fung_reduced_volume(double h);

/// Stress-free RBC reference shape: the Evans-Fung shape with its thickness factor chosen so the
/// reduced volume is nu (to 1e-12), scaled to unit area radius. nu in [0.3, 0.74] (the family's maximum is 0.743;
/// the published shape, h = 1, has nu = 0.6444). Needs p >= 5.
sh::ShVector rbc_reference(int p, double nu = 0.64);

/// Stress-free capsule reference shape: the prolate spheroid (axis z) with reduced volume nu,
/// scaled to unit area radius. nu in (0, 1]; nu = 1 is the unit sphere.
sh::ShVector capsule_reference(int p, double nu = 0.98);

/// Semi-axes (a, a, c), c >= a, of the prolate spheroid with reduced volume nu and unit area radius.
Eigen::Vector2d prolate_axes(double nu);

/// Exact surface area of the ellipsoid with semi-axes a, b, c (Legendre's formula with
/// incomplete elliptic integrals).
double ellipsoid_area(double a, double b, double c);

}  // namespace bics::surface::shapes
