#pragma once
// Kernels of plane-wall domains are isotropic in the wall plane: for a target and a source at heights
// x_t, x_s (x normal to the walls) and lateral offset rho = (y, z)_t - (y, z)_s, rhat = rho/|rho|,
//   G_00 = g0,  G_a0 = g1 rhat_a,  G_0a = g2 rhat_a,  G_ab = g3 delta_ab + g4 rhat_a rhat_b,
//   P_0  = p0,  P_a  = p1 rhat_a                 (a, b in-plane; u = G F/(8 pi mu), p = P.F/(8 pi))
// with seven scalar functions of (|rho|, x_t, x_s). The two-wall evaluators (exact and tabulated)
// produce these scalars with their d/d|rho| and d/dx_t; the tensor and its stress are assembled here
// for every evaluator alike.
#include <Eigen/Core>
#include <array>

namespace bics::kernels {

struct WallScalars {
  std::array<double, 5> g{}, g_rho{}, g_x{};  // values, d/d|rho|, d/dx_target
  std::array<double, 2> p{};                  // pressure scalars
  WallScalars& operator+=(const WallScalars& o);
  WallScalars& operator-=(const WallScalars& o);
};

/// G (velocity row, force column) for lateral offset rho (y, z components).
Eigen::Matrix3d assemble_tensor(const WallScalars& s, const Eigen::Vector2d& rho);

/// Stress tensor of the flow at the target due to a unit force e_i at the source:
/// T[i](j, k) = -delta_jk P_i + dG_ji/dx_k + dG_ki/dx_j (derivatives at the target).
std::array<Eigen::Matrix3d, 3> assemble_stress(const WallScalars& s, const Eigen::Vector2d& rho);

/// The free-space Stokeslet as scalars (target height xt, source height xs).
WallScalars stokeslet_scalars(double rho, double xt, double xs);

/// The scalars in the frame reflected about a plane x = const (normal components change sign).
WallScalars reflected(const WallScalars& s);

/// Far field between walls at x' = 0 and x' = H (x' = heights above the lower wall): the
/// Hele-Shaw dipole G_ab = 12 x'(H-x') x0'(H-x0')/H^3 (2 rhat_a rhat_b - delta_ab)/rho^2 and its
/// pressure P_a = 24 x0'(H-x0')/H^3 rhat_a/rho; exact up to terms that decay like exp(-pi rho/H).
WallScalars hele_shaw(double rho, double xt, double xs, double H);

}  // namespace bics::kernels
