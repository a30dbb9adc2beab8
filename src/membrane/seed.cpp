#include "bics/membrane/seed.hpp"

#include <sstream>

#include "bics/util/error.hpp"

namespace bics::membrane {

SkalakModuli from_seed(const SeedMembrane& seed) {
  require(seed.kappa_s > 0.0, "seed membrane: kappa_s must be positive");
  require(seed.kappa_alpha_over_kappa_s > 0.0, "seed membrane: kappa_alpha/kappa_s must be positive");
  require(seed.kappa >= 0.0, "seed membrane: the bending rigidity kappa must not be negative");
  return {seed.kappa_s / 3.0, seed.kappa_alpha_over_kappa_s, seed.kappa};
}

double capillary_from_seed(double Ca_seed) {
  require(Ca_seed > 0.0, "seed capillary number must be positive");
  return 3.0 * Ca_seed;
}

std::string describe_seed_conversion(const SeedMembrane& seed, double Ca_seed) {
  const SkalakModuli m = from_seed(seed);
  std::ostringstream s;
  s.precision(6);
  s << "seed membrane (Krueger's Skalak form kappa_s (I1^2 + 2 I1 - 2 I2)/12 + kappa_alpha I2^2/12):\n"
    << "  kappa_s = " << seed.kappa_s << ", kappa_alpha/kappa_s = " << seed.kappa_alpha_over_kappa_s
    << "  ->  Skalak G_s = kappa_s/3 = " << m.Gs << ", C = kappa_alpha/kappa_s = " << m.C << "\n"
    << "  Ca_seed = mu gamma_dot R/kappa_s = " << Ca_seed << "  ->  Ca = mu gamma_dot R/G_s = "
    << capillary_from_seed(Ca_seed) << "\n";
  if (seed.kappa > 0.0) s << "  bending kappa = " << seed.kappa << "  ->  kappa_b = " << m.kappa_b << "\n";
  return s.str();
}

}  // namespace bics::membrane
