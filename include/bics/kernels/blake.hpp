#pragma once
// One plane wall: Blake's (1971) image system for the Stokeslet. The wall is the plane x = x_w
// (x: the paper's wall-normal axis); the fluid lies on the side `side` (+1: x > x_w, -1: x < x_w).
// G vanishes on the wall. In local coordinates with the normal as third axis, height h of the
// source above the wall, image point y* (the mirror of y), r = x - y, R = x - y*:
//   G_ij = S_ij(r) - S_ij(R) + 2 h M_jk d/dR_k [ h R_i/R^3 - delta_i3/R - R_i R_3/R^3 ],
//   M = diag(1, 1, -1)  (Blake 1971; Pozrikidis 1992, section 2.5).
// The regular remainder G - S is smooth at coincident points: at the source it is -3/(4h) for
// forces along the wall and -3/(2h) normal to it.
#include <array>

#include "bics/kernels/kernel.hpp"
#include "bics/kernels/wall_scalars.hpp"

namespace bics::kernels {

/// The one-wall Green's function for one target and one source, u = G F/(8 pi mu).
/// regular: G - S instead of G.
Eigen::Matrix3d blake_tensor(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double wall_x, int side, bool regular);

/// Pressure vector P_j of the one-wall flow at x due to a force at y: p = P.F/(8 pi mu).
///   P_j = 2 r_j/r^3 - 2 R_j/R^3 - 4 h M_jk d/dR_k (R_3/R^3)  (local axes as above)
Eigen::Vector3d blake_pressure(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double wall_x, int side,
                               bool regular);

/// Stress tensor of the one-wall Green's function, T[i](j, k) = T_ijk(y, x): the stress sigma_jk at y
/// (times 8 pi) of the flow due to a unit force e_i at x, -delta_jk P_i + dG_ji/dy_k + dG_ki/dy_j.
/// The double layer is u_i(x) = sum T_ijk(y, x) m_j n_k; free space gives -6 rhat_i rhat_j rhat_k/|rhat|^5.
/// Velocity gradients by forward-mode differentiation of the closed form (exact to round-off).
std::array<Eigen::Matrix3d, 3> blake_stress(const Eigen::Vector3d& y, const Eigen::Vector3d& x, double wall_x, int side,
                                            bool regular);

/// The image part (G - S) of the one-wall kernel as the scalars of wall_scalars.hpp, with exact
/// derivatives (target height xt, source height xs, lateral distance rho).
/// derivatives = false leaves g_rho and g_x zero (and is several times cheaper).
WallScalars blake_image_scalars(double rho, double xt, double xs, double wall_x, int side, bool derivatives = true);

/// u(x_t) += sum_s sum_w G^img_w(x_t, y_s) q_s: the image parts (G - S) of the walls w (planes
/// x = wall_x[w], fluid on side[w]) summed over sources, in Cartesian form (one square root per
/// pair and wall; no tensor is assembled). The sum the two-wall kernel's image part needs.
void add_blake_image_stokeslets(const Points& x, const Points& y, const Points& q, Points& u, const double* wall_x,
                                const int* side, int walls);

class BlakeKernel : public Kernel {
 public:
  BlakeKernel(double wall_x, int side);
  std::string name() const override;
  void stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const override;
  void stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const override;
  bool has_regular_part() const override { return true; }
  void regular_stokeslet(const Points& x, const Points& y, const Points& q, Points& u) const override;
  void regular_stresslet(const Points& x, const Points& y, const Points& n, const Points& m, Points& u) const override;

  double wall() const { return xw_; }
  int side() const { return side_; }

 private:
  double xw_;
  int side_;
};

}  // namespace bics::kernels
