#include <cmath>
#include <sstream>

#include "bics/membrane/law.hpp"
#include "bics/util/error.hpp"

namespace bics::membrane {

namespace {
std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
}  // namespace

// ---- hyperelastic: tension tensor and its surface divergence --------------------------------

void HyperelasticLaw::add_load(const Surface& x, const Surface& X, GridVector& f) const {
  const sh::ShTransform& tr = x.transform();
  require(tr.order() == X.transform().order(), "membrane law: current and reference surfaces must share one grid");
  const GridField& E = x.E();
  const GridField& F = x.F();
  const GridField& G = x.G();
  const GridField& E0 = X.E();
  const GridField& F0 = X.F();
  const GridField& G0 = X.G();
  const GridField det = E * G - F * F, det0 = E0 * G0 - F0 * F0;
  const GridField W = det.sqrt();
  const int nlat = tr.grid().nlat(), nlon = tr.grid().nlon();
  // contravariant tension components tau^{ab}, times W
  GridField t_tt(nlat, nlon), t_tp(nlat, nlon), t_pp(nlat, nlon);
  for (int i = 0; i < nlat; ++i)
    for (int k = 0; k < nlon; ++k) {
      const double J2 = det(i, k) / det0(i, k), J = std::sqrt(J2);
      const double I1 = (G0(i, k) * E(i, k) - 2.0 * F0(i, k) * F(i, k) + E0(i, k) * G(i, k)) / det0(i, k) - 2.0;
      const double I2 = J2 - 1.0;
      const double a = 2.0 / J * W1(I1, I2), b = 2.0 * J * W2(I1, I2);
      // tau^{ab} = a G0^{ab} + b g^{ab}
      const double w = W(i, k);
      t_tt(i, k) = w * (a * G0(i, k) / det0(i, k) + b * G(i, k) / det(i, k));
      t_tp(i, k) = w * (-a * F0(i, k) / det0(i, k) - b * F(i, k) / det(i, k));
      t_pp(i, k) = w * (a * E0(i, k) / det0(i, k) + b * E(i, k) / det(i, k));
    }
  // f = (d_theta V_theta + d_phi V_phi)/W with V_a = W tau^{ab} x_b.
  // V_theta is smooth on the sphere (spectral theta-derivative); V_phi is smooth along rings only.
  for (int c = 0; c < 3; ++c) {
    const GridField Vt = t_tt * x.x_theta()[c] + t_tp * x.x_phi()[c];
    const GridField Vp = t_tp * x.x_theta()[c] + t_pp * x.x_phi()[c];
    f[c] += (tr.synthesize(tr.analyze(Vt), sh::Deriv::Theta) + tr.d_phi(Vp)) / W;
  }
}

double HyperelasticLaw::energy(const Surface& x, const Surface& X) const {
  const GridField det = x.E() * x.G() - x.F() * x.F();
  const GridField det0 = X.E() * X.G() - X.F() * X.F();
  const GridField I1 = (X.G() * x.E() - 2.0 * X.F() * x.F() + X.E() * x.G()) / det0 - 2.0;
  const GridField I2 = det / det0 - 1.0;
  GridField w(I1.rows(), I1.cols());
  for (Eigen::Index j = 0; j < w.size(); ++j) w(j) = W(I1(j), I2(j));
  return X.integrate(w);  // per unit reference area
}

SkalakLaw::SkalakLaw(double Gs, double C) : Gs_(Gs), C_(C) {
  require(Gs > 0.0, "Skalak law: the shear modulus G_s must be positive (got " + fmt(Gs) + ")");
  require(C > -0.5, "Skalak law: the area-dilation ratio C must exceed -1/2 for a stable law (got " + fmt(C) + ")");
}
std::string SkalakLaw::describe() const {
  return "Skalak shear/area elasticity: G_s = " + fmt(Gs_) + ", C = " + fmt(C_);
}
double SkalakLaw::W(double I1, double I2) const { return 0.25 * Gs_ * (I1 * I1 + 2.0 * I1 - 2.0 * I2 + C_ * I2 * I2); }
double SkalakLaw::W1(double I1, double) const { return 0.5 * Gs_ * (I1 + 1.0); }
double SkalakLaw::W2(double, double I2) const { return 0.5 * Gs_ * (C_ * I2 - 1.0); }

NeoHookeanLaw::NeoHookeanLaw(double Gs) : Gs_(Gs) {
  require(Gs > 0.0, "neo-Hookean law: the shear modulus G_s must be positive (got " + fmt(Gs) + ")");
}
std::string NeoHookeanLaw::describe() const { return "neo-Hookean shear elasticity: G_s = " + fmt(Gs_); }
double NeoHookeanLaw::W(double I1, double I2) const { return 0.5 * Gs_ * (I1 - 1.0 + 1.0 / (I2 + 1.0)); }
double NeoHookeanLaw::W1(double, double) const { return 0.5 * Gs_; }
double NeoHookeanLaw::W2(double, double I2) const { return -0.5 * Gs_ / ((I2 + 1.0) * (I2 + 1.0)); }

// ---- bending ------------------------------------------------------------------------------

HelfrichLaw::HelfrichLaw(double kappa_b, double c0) : kb_(kappa_b), c0_(c0) {
  require(kappa_b > 0.0, "Helfrich bending: the bending modulus kappa_b must be positive (got " + fmt(kappa_b) + ")");
}
std::string HelfrichLaw::describe() const {
  return "Helfrich bending: kappa_b = " + fmt(kb_) + ", spontaneous curvature c0 = " + fmt(c0_);
}
void HelfrichLaw::add_load(const Surface& x, const Surface&, GridVector& f) const {
  const GridField& H = x.mean_curvature();
  const GridField& K = x.gaussian_curvature();
  const GridField fn = -kb_ * (2.0 * x.laplace_beltrami(H) + (2.0 * H + c0_) * (2.0 * H * H - c0_ * H - 2.0 * K));
  for (int c = 0; c < 3; ++c) f[c] += fn * x.normal()[c];
}
double HelfrichLaw::energy(const Surface& x, const Surface&) const {
  const GridField s = 2.0 * x.mean_curvature() + c0_;
  return 0.5 * kb_ * x.integrate(s * s);
}

// ---- surface tension ----------------------------------------------------------------------

SurfaceTensionLaw::SurfaceTensionLaw(double sigma) : sigma_(sigma) {
  require(sigma > 0.0, "surface tension: sigma must be positive (got " + fmt(sigma) + ")");
}
std::string SurfaceTensionLaw::describe() const { return "isotropic surface tension: sigma = " + fmt(sigma_); }
void SurfaceTensionLaw::add_load(const Surface& x, const Surface&, GridVector& f) const {
  for (int c = 0; c < 3; ++c) f[c] += 2.0 * sigma_ * x.mean_curvature() * x.normal()[c];
}
double SurfaceTensionLaw::energy(const Surface& x, const Surface&) const { return sigma_ * x.area(); }

}  // namespace bics::membrane
