#pragma once
// Per-wavenumber image of the free Stokeslet between walls at x' = 0 and x' = H (internal to the
// two-wall evaluators). Local frame per wavevector: n (wall normal), k (along the wavevector),
// t (transverse). The image's Fourier transforms are
//   G^_nn = Wn, G^_kn = i Un, G^_nk = -i Wk, G^_kk = Uk, G^_tt = Tt,
//   pressure for F_n: Pn, for F_k: -i Pk,
// with U = (1/k) dW/dx' (continuity) and D. = d/dx' of each.
namespace bics::kernels::lm {

struct Modes {
  double k = 0.0;
  bool series = false;  // kH < 1: series basis (see liron_mochon.cpp)
  double cn[4] = {0, 0, 0, 0}, ck[4] = {0, 0, 0, 0}, E = 0.0, F = 0.0;
};

struct Values {
  double Wn, Un, Wk, Uk, Tt, Pn, Pk;
  double DWn, DUn, DWk, DUk, DTt;
};

/// Image coefficients at wavenumber k for a source at height xs in (0, H).
Modes image_modes(double k, double xs, double H);
/// The image at target height xt.
Values evaluate(const Modes& m, double xt, double H);
/// The one-wall (x' = 0) image alone, the Fourier form of Blake's image system.
Values lower_wall_image(double k, double xs, double xt);
/// The images of both walls taken alone (Blake's system for each wall), summed.
Values wall_images(double k, double xs, double xt, double H);
/// a -= b for every field
void subtract(Values& a, const Values& b);

/// J0, J1, J1/x, J2, J2/x at x >= 0 (series below x = 0.5).
struct Bessel {
  double J0, J1, J1x, J2, J2x;
};
Bessel bessel(double x);

/// The 17 Hankel integrands at k for lateral distance rho (already including the 1/(2 pi)):
/// [0..4] scalars g, [5..9] d/drho, [10..14] d/dx_t, [15..16] pressure.
void integrands(double k, double rho, const Values& v, double out[17]);
void integrands(double k, const Bessel& b, const Values& v, double out[17]);

}  // namespace bics::kernels::lm
