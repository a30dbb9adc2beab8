#pragma once
// The paper's membrane parameters (Shen et al., PRL 120, 268102, 2018), mapped onto bics'
// laws in this one place.
//
// The paper writes the shear/area energy as kappa_s (I1^2 + 2 I1 - I2)/12 + kappa_alpha I2^2/12
// (Krueger's form) and the bending energy as (kappa/2) H^2 with H the mean curvature. Taken
// literally, the -I2 term leaves the reference shape prestressed (isotropic tension kappa_s/6);
// Krueger's Skalak law, which the paper cites, has -2 I2, and term by term against the standard
// Skalak form W = (G_s/4)(I1^2 + 2 I1 - 2 I2) + (C G_s/4) I2^2 it gives
//     G_s = kappa_s/3,   C = kappa_alpha/kappa_s  (= 200 in the paper),
// so the paper's Ca = mu gamma_dot R/kappa_s is Ca_bics = mu gamma_dot R/G_s = 3 Ca_shen2018.
// Bending: the paper's H is read as the total curvature 2H (Helfrich's (kappa/2)(c1 + c2)^2), so
// kappa_b = kappa.
#include <string>

namespace bics::membrane {

struct Shen2018Membrane {
  double kappa_s = 1.0;  // the paper's shear modulus
  double kappa_alpha_over_kappa_s = 200.0;
  double kappa = 0.0;  // bending rigidity; 0: no bending term
};

struct SkalakModuli {
  double Gs, C, kappa_b;
};

/// The explicit conversion above.
SkalakModuli from_shen2018(const Shen2018Membrane& paper);
/// Capillary number with G_s from the paper's (defined with kappa_s).
double capillary_from_shen2018(double Ca_shen2018);
/// The conversion as printed at start-up.
std::string describe_shen2018_conversion(const Shen2018Membrane& paper, double Ca_shen2018);

}  // namespace bics::membrane
