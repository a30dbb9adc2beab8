#include "bics/membrane/shen2018.hpp"

#include <sstream>

#include "bics/util/error.hpp"

namespace bics::membrane {

SkalakModuli from_shen2018(const Shen2018Membrane& paper) {
  require(paper.kappa_s > 0.0, "the paper's membrane: kappa_s must be positive");
  require(paper.kappa_alpha_over_kappa_s > 0.0, "the paper's membrane: kappa_alpha/kappa_s must be positive");
  require(paper.kappa >= 0.0, "the paper's membrane: the bending rigidity kappa must not be negative");
  return {paper.kappa_s / 3.0, paper.kappa_alpha_over_kappa_s, paper.kappa};
}

double capillary_from_shen2018(double Ca_shen2018) {
  require(Ca_shen2018 > 0.0, "the paper's capillary number must be positive");
  return 3.0 * Ca_shen2018;
}

std::string describe_shen2018_conversion(const Shen2018Membrane& paper, double Ca_shen2018) {
  const SkalakModuli m = from_shen2018(paper);
  std::ostringstream s;
  s.precision(6);
  s << "the paper's membrane (Krueger's Skalak form kappa_s (I1^2 + 2 I1 - 2 I2)/12 + kappa_alpha I2^2/12):\n"
    << "  kappa_s = " << paper.kappa_s << ", kappa_alpha/kappa_s = " << paper.kappa_alpha_over_kappa_s
    << "  ->  Skalak G_s = kappa_s/3 = " << m.Gs << ", C = kappa_alpha/kappa_s = " << m.C << "\n"
    << "  Ca_shen2018 = mu gamma_dot R/kappa_s = " << Ca_shen2018
    << "  ->  Ca = mu gamma_dot R/G_s = " << capillary_from_shen2018(Ca_shen2018) << "\n";
  if (paper.kappa > 0.0) s << "  bending kappa = " << paper.kappa << "  ->  kappa_b = " << m.kappa_b << "\n";
  return s.str();
}

}  // namespace bics::membrane
