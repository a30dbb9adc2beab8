#pragma once
// The Green's-function interface of the boundary-integral solver. A domain (free space, one wall,
// two walls, periodic boxes) is one Kernel object; the solver never asks which.
//
// Normalization (docs/theory.md): velocity u = G . F/(8 pi mu) of a point force F, with the
// free-space Stokeslet S_ij = delta_ij/r + r_i r_j/r^3 and stresslet T_ijk = -6 r_i r_j r_k/r^5,
// r = x - y. Double layer with density m at y, normal n(y):
//     u_i(x) = sum_y T_ijk(y, x) m_j n_k,   T_ijk(y, x) = -6 rhat_i rhat_j rhat_k/|rhat|^5, rhat = y - x.
//
// Singular part: every kernel is S (or T) + a regular remainder that is smooth at x = y. The
// on-surface (singular) quadrature treats the free-space part; the remainder, if any, is
// integrated by the smooth rule (regular_* below).
#include <Eigen/Core>
#include <cmath>
#include <string>

namespace bics::kernels {

/// n points or vectors, one per row.
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

class TwoWallSpectralSum;

class Kernel {
 public:
  virtual ~Kernel() = default;
  virtual std::string name() const = 0;

  /// u(x_t) += sum_s G(x_t, y_s) q_s for every target t (q: point forces, i.e. density x weight).
  virtual void stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const = 0;
  /// u(x_t) += sum_s T(y_s, x_t) : m_s n_s (m: density x weight, n: unit normal at y_s).
  virtual void stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const = 0;

  /// Whether the kernel differs from free space (has a regular remainder).
  virtual bool has_regular_part() const { return false; }
  /// The same sums with G - S and T - T_free (smooth at coincident points). Default: nothing.
  virtual void regular_stokeslet(const Points&, const Points&, const Points&, Points&) const {}
  virtual void regular_stresslet(const Points&, const Points&, const Points&, const Points&, Points&) const {}

  /// Whether the regular remainder splits into wall images (closed form and cheap, but singular
  /// just beyond the walls, so that a cell near a wall needs a fine grid for them) and a part
  /// smooth on the scale of the domain (costly, integrated on the order-p grid): regular = image + smooth.
  virtual bool splits_regular_part() const { return false; }
  virtual void image_stokeslet(const Points&, const Points&, const Points&, Points&) const {}
  virtual void image_stresslet(const Points&, const Points&, const Points&, const Points&, Points&) const {}
  virtual void smooth_stokeslet(const Points&, const Points&, const Points&, Points&) const {}
  virtual void smooth_stresslet(const Points&, const Points&, const Points&, const Points&, Points&) const {}
  /// Distance from x to the nearest wall (infinity without walls).
  virtual double wall_distance(const Eigen::Vector3d&) const { return INFINITY; }
  /// Laterally periodic kernels: the lattice vector L that makes d - L shortest (d = target - source);
  /// the solver adds it to a source cell's points for its near-field parts. Zero otherwise.
  virtual Eigen::Vector3d lattice_shift(const Eigen::Vector3d&) const { return Eigen::Vector3d::Zero(); }
  /// The fast sum of the smooth part by its Ewald-type split, where the kernel has one enabled
  /// (the periodic box between two walls, numerics.wall_smooth = "spectral"); null otherwise.
  virtual const TwoWallSpectralSum* spectral_smooth() const { return nullptr; }
};

/// Unbounded fluid: G = S, T = T_free, no regular remainder.
class FreeSpaceKernel : public Kernel {
 public:
  std::string name() const override { return "free space"; }
  void stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const override;
  void stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const override;
};

/// Free-space sums for one target, used by the singular quadrature: returns sum_s S(x, y_s) q_s.
Eigen::Vector3d stokeslet_sum(const Eigen::Vector3d& x, const Points& y, const Points& q);
/// sum_s T(y_s, x) : m_s n_s.
Eigen::Vector3d stresslet_sum(const Eigen::Vector3d& x, const Points& y, const Points& n, const Points& m);

}  // namespace bics::kernels
