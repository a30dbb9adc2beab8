#pragma once
// Two parallel walls (Liron & Mochon 1976): walls at x = -W/2 and x = +W/2, fluid between.
// G = S + G_W. The wall correction G_W is a homogeneous Stokes flow whose Fourier transform in the
// wall plane is found per wavenumber k (docs/theory.md section 5): its wall-normal velocity in the basis
// {e^(-k x'), x' e^(-k x'), e^(-k(W-x')), (W-x') e^(-k(W-x'))} (x' = x + W/2; for kW < 1 a
// series basis without the near-dependence of those four), its normal vorticity in
// {e^(-k x'), e^(-k(W-x'))}, such that S + G_W has zero velocity on both walls; Hankel transforms
// (J0, J1, J2) give the seven scalars of wall_scalars.hpp.
//
// Two evaluators behind one Kernel:
//  - exact: the Hankel integrals by adaptive Gauss-Legendre quadrature (relative accuracy
//    about 1e-11 away from the walls), the reference;
//  - fast: G_W = (Blake images of both walls, closed form) + R, with the remainder R (smooth on
//    the scale W: its singularities lie at least W outside the gap) tabulated on (|rho|, x_t, x_s),
//    x_s in one half of the gap by symmetry, and interpolated by local polynomials; from |rho| = W on,
//    where S and the images cancel down to the 1/rho^2 decay of G, G - (Hele-Shaw dipole) is
//    tabulated instead, and beyond |rho| = rho_far the Hele-Shaw dipole alone (exact up to
//    exp(-pi rho/W)). Tables are built once per gap and tolerance
//    (in parallel over MPI ranks) and may be cached in an HDF5 file.
#include <mpi.h>
#include <cmath>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "bics/kernels/kernel.hpp"
#include "bics/kernels/wall_scalars.hpp"

namespace bics::kernels {

/// The exact (reference) evaluator of the two-wall correction.
class TwoWallExact {
 public:
  explicit TwoWallExact(double gap, double tol = 1e-12);
  double gap() const { return W_; }
  /// G_W scalars (G - S) at a target of height xt from a source of height xs (paper axes, |x| < W/2)
  /// at lateral distance rho.
  WallScalars correction(double rho, double xt, double xs) const;
  /// G_W minus the Blake images of both walls (the smooth remainder R).
  WallScalars remainder(double rho, double xt, double xs) const;

 private:
  WallScalars integrate(double rho, double xt, double xs, bool subtract_blake) const;
  double W_, tol_;
};

/// Tabulated remainder R (see above) with the Hele-Shaw far field.
class TwoWallTable {
 public:
  struct Options {
    double tol = 1e-6;  // requested accuracy of G relative to |G|
    std::string cache;  // HDF5 file to read the table from or write it to ("" = none)
    MPI_Comm comm = MPI_COMM_SELF;
  };
  TwoWallTable(double gap, const Options& opt);
  TwoWallTable(double gap) : TwoWallTable(gap, Options{}) {}
  double gap() const { return W_; }
  double tol() const { return tol_; }
  double rho_far() const { return rho_far_; }
  /// From these |rho| on the far part is interpolated with 6 and with 4 nodes per direction.
  double rho_stencil6() const { return rho_sten6_; }
  double rho_stencil4() const { return rho_sten4_; }
  std::size_t nodes() const { return (data_.size() + far_.size()) / 7; }
  std::size_t bytes() const { return (data_.size() + far_.size()) * sizeof(double); }
  double build_seconds() const { return build_seconds_; }
  bool loaded_from_cache() const { return from_cache_; }
  /// G_W scalars (G - S) as the exact evaluator defines them; with derivatives false only the
  /// velocity scalars g (no derivatives, no pressure: what G itself needs).
  WallScalars correction(double rho, double xt, double xs, bool derivatives = true) const;
  /// G_W minus the Blake images of both walls: the part smooth on the scale W.
  WallScalars smooth(double rho, double xt, double xs, bool derivatives = true) const;
  /// G minus the Hele-Shaw dipole, for rho >= rho_mid() only (zero beyond rho_far()).
  WallScalars beyond_hele_shaw(double rho, double xt, double xs, bool derivatives = false) const;
  double rho_mid() const { return rho_mid_; }
  /// The tabulated near part of it (|rho| < W), for tests.
  WallScalars remainder(double rho, double xt, double xs, bool derivatives = true) const;

 private:
  void build(MPI_Comm comm);
  bool read_cache(const std::string& file);
  void write_cache(const std::string& file) const;
  double W_, tol_, rho_far_ = 0.0;
  int nr_ = 0, nt_ = 0, ns_ = 0;  // nodes in |rho| (with ghost layers at rho < 0), x_t, x_s
  int sten_ = 0, ghost_ = 0;      // interpolation stencil (degree + 1), ghost layers
  double hr_ = 0.0, ht_ = 0.0, hs_ = 0.0;
  // stencil of n nodes per direction (0: the table's own, sten_)
  WallScalars interpolate(const std::vector<double>& table, int r_lo, int r_hi, double rho, double xt, double xs,
                          bool derivatives, int n = 0, bool blend = false) const;
  // the closed-form part C of the near remainder R, x_s <= 0 (see two_wall_table.cpp)
  WallScalars edge_blend(double rho, double xt, double xs, bool derivatives) const;
  // the far part with the smallest stencil that keeps its tolerance at this rho (see far_stencils)
  WallScalars interpolate_far(double rho, double xt, double xs, bool derivatives) const;
  // From which rho on the far part may be interpolated with 4 and 6 nodes per direction instead of
  // sten_: G - (Hele-Shaw) decays like exp(-pi rho/W) relative to G, so far out a lower degree
  // keeps the tolerance. Measured on the table itself, against its full stencil, at sampled points.
  void far_stencils();
  double rho_sten4_ = 0.0, rho_sten6_ = 0.0;
  int nr_near_ = 0, r0_far_ = 0;  // rho nodes [0, nr_near_) of the near part, [r0_far_, nr_) of the far part
  double rho_mid_ = 0.0;          // near part (remainder R) below, far part (G - Hele-Shaw) above
  std::vector<double> data_;      // R at [is][it][ir][7]
  std::vector<double> far_;       // G - Hele-Shaw at the same nodes (rho >= rho_mid - stencil)
  double build_seconds_ = 0.0;
  bool from_cache_ = false;
};

/// The two-wall kernel. exact: every evaluation by quadrature (slow, for reference and tests).
class TwoWallKernel : public Kernel {
 public:
  /// Fast evaluator at tolerance tol (table built on construction).
  TwoWallKernel(double gap, const TwoWallTable::Options& opt);
  /// Exact evaluator.
  explicit TwoWallKernel(double gap);
  std::string name() const override;
  void stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const override;
  void stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const override;
  bool has_regular_part() const override { return true; }
  void regular_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const override;
  void regular_stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const override;

  bool splits_regular_part() const override { return true; }
  void image_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const override;
  void image_stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const override;
  void smooth_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const override;
  void smooth_stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const override;
  double wall_distance(const Eigen::Vector3d& x) const override { return 0.5 * W_ - std::abs(x[0]); }

  double gap() const { return W_; }
  const TwoWallTable* table() const { return table_.get(); }
  /// G (or G - S) for one pair, u = G F/(8 pi mu).
  Eigen::Matrix3d tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y, bool regular) const;
  /// G - S minus the Blake images of both walls for one pair (the part smooth on the scale W), and
  /// its stress kernel (arguments as for stress()).
  Eigen::Matrix3d smooth_tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y) const;
  std::array<Eigen::Matrix3d, 3> smooth_stress(const Eigen::Vector3d& y, const Eigen::Vector3d& x) const;
  /// T[i](j, k) = T_ijk(y, x): stress at y of the flow due to a unit force e_i at x (or its regular part).
  std::array<Eigen::Matrix3d, 3> stress(const Eigen::Vector3d& y, const Eigen::Vector3d& x, bool regular) const;

 private:
  WallScalars scalars(double rho, double xt, double xs, bool derivatives) const;
  WallScalars smooth_scalars(double rho, double xt, double xs, bool derivatives) const;
  double W_;
  std::unique_ptr<TwoWallExact> exact_;
  std::unique_ptr<TwoWallTable> table_;
};

/// Drag ratio F/(6 pi mu a U) of a rigid sphere of radius a translating along the walls with its
/// centre on the mid-plane, from 1/f = 1 + (3a/4) <<G'_zz>>: the regular part averaged over source
/// and target both on the sphere (the mean of a biharmonic function over a sphere is exactly
/// (1 + a^2/6 lap) of its centre value, so this is Faxen's law for the force at both ends). Exact
/// through (a/l)^5, l = W/2: at the mid-plane the reflected flow has no rate of strain or vorticity
/// at the centre (mirror symmetry), so the sphere carries no induced stresslet or rotlet, and the
/// first neglected term, from its response to the reflected flow's second gradients, is (a/l)^6.
/// G: any two-wall kernel (the exact one for a reference); 528 tensor evaluations.
double midplane_drag_expansion(const TwoWallKernel& G, double a);

}  // namespace bics::kernels

namespace bics::kernels {

/// The two-wall kernel laterally periodic with the box Ly x Lz (y, z):
///   G_per(x, y) = sum over (m, n) of G(x, y + m Ly e_y + n Lz e_z).
/// Images closer than rho_c (laterally) are summed with the base kernel; for all others G is the
/// Hele-Shaw dipole A(x_t, x_s) (2 rr/r^2 - I)/r^2 to within exp(-pi rho_c/W), and their sum is the
/// lattice sum of that dipole (rows of csc^2 along z, exponentially convergent over the rows along y)
/// minus the dipoles of the near images. That lattice sum converges only conditionally (a force-free
/// cell off the mid-plane still has a net Hele-Shaw dipole, its forces weighted by x'(W - x'));
/// its value here is the periodic-pressure (Ewald) one: no mean pressure gradient along the walls,
/// as in a box with periodic boundaries. (Summed over a disk of images instead, the result is
/// lower by pi/(Ly Lz) times the net dipole: tested.)
class PeriodicTwoWall {
 public:
  /// base: a two-wall kernel of the same gap; rho_c: the radius of the directly summed images
  /// (default: the base table's rho_far, beyond which it is the Hele-Shaw term to its tolerance).
  PeriodicTwoWall(const TwoWallKernel& base, double Ly, double Lz, double rho_c = 0.0);
  /// G_per (or G_per minus the free-space Stokeslet of the image y itself when regular).
  Eigen::Matrix3d tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y, bool regular) const;
  /// G_per minus the image y itself: the Hele-Shaw dipoles of all other images (lattice sum) plus
  /// G minus Hele-Shaw for those within rho_c. Smooth near x = y.
  Eigen::Matrix3d periodic_part(const Eigen::Vector3d& x, const Eigen::Vector3d& y) const;
  /// The stress kernel of G_per, T[i](j, k) = T_ijk(y, x) (stress at y of a unit force e_i at x and
  /// its images), or its regular part; and the part of it due to the images other than x itself.
  /// The pressure is the periodic one (no mean gradient), as for the velocity.
  std::array<Eigen::Matrix3d, 3> stress(const Eigen::Vector3d& y, const Eigen::Vector3d& x, bool regular) const;
  std::array<Eigen::Matrix3d, 3> periodic_stress(const Eigen::Vector3d& y, const Eigen::Vector3d& x) const;

  /// Lattice sums of the two-dimensional potential log r: with zeta = z + i y and
  /// f(zeta) = sum_m log sin(pi (zeta - i m Ly)/Lz) (rows along z, m = 0, +-1, ...), f1, f2, f3 its
  /// first, second and third derivatives, the rows +m and -m taken together. Then the gradient of
  /// sum log r is (-Im f1, Re f1) in (y, z), up to the linear term of the periodic value.
  struct LatticeSums {
    std::complex<double> f1, f2, f3;
  };
  LatticeSums lattice_sums(const Eigen::Vector2d& rho, bool exclude_central) const;
  /// The same without the term (0, 0), interpolated from a table over the box and a margin when
  /// rho lies in it, else summed.
  LatticeSums lattice_sums_excluding_central(const Eigen::Vector2d& rho) const;
  /// The lattice sum over all (m, n) of (2 rr/r^2 - I)/r^2, r = rho - (m Ly, n Lz), as the (y, z)
  /// block (periodic-pressure value), optionally without the term (0, 0) (finite at rho = 0 then).
  Eigen::Matrix2d dipole_lattice(const Eigen::Vector2d& rho, bool exclude_central = false) const;
  /// dipole_lattice(rho, true) from the table.
  Eigen::Matrix2d dipole_lattice_excluding_central(const Eigen::Vector2d& rho) const;
  double rho_c() const { return rho_c_; }

 private:
  const TwoWallKernel& base_;
  double Ly_, Lz_, rho_c_;
  // lattice_sums(rho, true) on a uniform grid: node (i, j) at (ylo + i h, zlo + j h), six values per
  // node (Re and Im of f1, f2, f3), interpolated three nodes inside its edges
  double h_ = 0, ylo_ = 0, zlo_ = 0;
  int ny_ = 0, nz_ = 0;
  std::vector<double> lattice_;
  Eigen::Matrix2d from_f2(std::complex<double> f2) const;
};
}  // namespace bics::kernels

namespace bics::kernels {

class TwoWallSpectral;

/// The periodic two-wall kernel for the solver, single and double layer. Its images and smooth
/// parts are those of the given pair of points; the solver shifts each source cell to its image
/// nearest the target cell (lattice_shift).
class PeriodicTwoWallKernel : public Kernel {
 public:
  PeriodicTwoWallKernel(double gap, const TwoWallTable::Options& opt, double Ly, double Lz);
  std::string name() const override;
  void stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const override;
  void stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const override;
  bool has_regular_part() const override { return true; }
  void regular_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const override;
  void regular_stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const override;
  bool splits_regular_part() const override { return true; }
  void image_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const override;
  void image_stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const override;
  void smooth_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const override;
  void smooth_stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const override;
  double wall_distance(const Eigen::Vector3d& x) const override { return base_.wall_distance(x); }
  const PeriodicTwoWall& periodic() const { return per_; }
  Eigen::Vector3d lattice_shift(const Eigen::Vector3d& d) const override;
  /// Sum the single layer's smooth part by the Ewald-type split at tolerance tol from now on
  /// (kernels/two_wall_spectral.hpp); the double layer keeps the table.
  void enable_spectral_smooth(double tol);
  const TwoWallSpectralSum* spectral_smooth() const override { return sum_.get(); }
  ~PeriodicTwoWallKernel() override;

 private:
  TwoWallKernel base_;
  PeriodicTwoWall per_;
  double Ly_, Lz_;
  std::unique_ptr<TwoWallSpectral> spectral_;
  std::unique_ptr<TwoWallSpectralSum> sum_;
};

}  // namespace bics::kernels
