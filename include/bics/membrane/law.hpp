#pragma once
// Membrane constitutive laws. Each computes, pointwise on the grid of the current surface,
// the load f that the membrane puts on the fluid (force per unit current area; the traction
// jump of the boundary integral equation) and its elastic energy E, with
//     dE[x; v] = - int f . v dA       for every virtual displacement v,
// which the consistency tests check. Material points are the grid points (theta, phi): the
// current and the reference surface must be evaluated on the same grid.
//
// Sign conventions (docs/membrane.md): H is bics' mean curvature (H = -1/a on a sphere of
// radius a with the outward normal), K the Gaussian curvature.
#include <memory>
#include <string>

#include "bics/surface/surface.hpp"

namespace bics::membrane {

using sh::GridField;
using sh::GridVector;
using surface::Surface;

class MembraneLaw {
 public:
  virtual ~MembraneLaw() = default;
  /// One line: the law and its parameters.
  virtual std::string describe() const = 0;
  /// The PETSc log event name of this law's load evaluation.
  virtual const char* event_name() const = 0;
  /// Adds the load on x's grid to f. X is the stress-free reference on the same grid.
  virtual void add_load(const Surface& x, const Surface& X, GridVector& f) const = 0;
  /// Elastic energy of x relative to X (grid quadrature).
  virtual double energy(const Surface& x, const Surface& X) const = 0;
};

/// Isotropic hyperelastic shear/area law with energy W(I1, I2) per unit *reference* area,
/// I1 = lambda1^2 + lambda2^2 - 2, I2 = lambda1^2 lambda2^2 - 1 (principal stretches lambda).
/// Cauchy tension tau = (2/J)(W_1 B + W_2 J^2 P) (B the left Cauchy-Green tensor of the
/// surface, P the tangential projector, J = lambda1 lambda2), load f = div_s tau.
class HyperelasticLaw : public MembraneLaw {
 public:
  void add_load(const Surface& x, const Surface& X, GridVector& f) const override;
  double energy(const Surface& x, const Surface& X) const override;
  /// W and its partial derivatives in I1 and I2.
  virtual double W(double I1, double I2) const = 0;
  virtual double W1(double I1, double I2) const = 0;
  virtual double W2(double I1, double I2) const = 0;
};

/// Skalak: W = (G_s/4)(I1^2 + 2 I1 - 2 I2 + C I2^2). C = K_alpha/G_s (area dilation).
class SkalakLaw : public HyperelasticLaw {
 public:
  SkalakLaw(double Gs, double C);
  std::string describe() const override;
  const char* event_name() const override { return "MembraneSkalak"; }
  double W(double I1, double I2) const override;
  double W1(double I1, double I2) const override;
  double W2(double I1, double I2) const override;
  double Gs() const { return Gs_; }
  double C() const { return C_; }

 private:
  double Gs_, C_;
};

/// Neo-Hookean (incompressible bulk): W = (G_s/2)(I1 - 1 + 1/(I2 + 1)).
class NeoHookeanLaw : public HyperelasticLaw {
 public:
  explicit NeoHookeanLaw(double Gs);
  std::string describe() const override;
  const char* event_name() const override { return "MembraneNeoHookean"; }
  double W(double I1, double I2) const override;
  double W1(double I1, double I2) const override;
  double W2(double I1, double I2) const override;

 private:
  double Gs_;
};

/// Helfrich bending: E = (kappa_b/2) int (2H + c0)^2 dA, so a sphere of radius a is stress-free
/// for c0 = 2/a. Load f = -kappa_b [2 Lap_s H + (2H + c0)(2H^2 - c0 H - 2K)] n.
class HelfrichLaw : public MembraneLaw {
 public:
  explicit HelfrichLaw(double kappa_b, double c0 = 0.0);
  std::string describe() const override;
  const char* event_name() const override { return "MembraneBending"; }
  void add_load(const Surface& x, const Surface& X, GridVector& f) const override;
  double energy(const Surface& x, const Surface& X) const override;

 private:
  double kb_, c0_;
};

/// Isotropic surface tension (drops): E = sigma A, load f = 2 sigma H n (Laplace's law).
class SurfaceTensionLaw : public MembraneLaw {
 public:
  explicit SurfaceTensionLaw(double sigma);
  std::string describe() const override;
  const char* event_name() const override { return "MembraneTension"; }
  void add_load(const Surface& x, const Surface& X, GridVector& f) const override;
  double energy(const Surface& x, const Surface& X) const override;

 private:
  double sigma_;
};

}  // namespace bics::membrane
