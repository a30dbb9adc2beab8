// Rigid particles by the completed double layer (Power & Miranda 1987) against exact results:
// Stokes drag and torque of a sphere, a free sphere in shear (docs/theory.md section 10), and Jeffery's (1922)
// rotation rate of a spheroid in shear, -1/(r^2 + 1) with its axis along the flow and -r^2/(r^2 + 1)
// along the gradient (r the aspect ratio).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "bics/solver/velocity.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;
namespace shapes = surface::shapes;
constexpr double pi = std::numbers::pi;

namespace {
struct RigidMotion {
  Eigen::Vector3d U, Omega;
  double residual;  // largest deviation of the returned velocities from U + Omega x r
};

// Solve for one rigid body and read its motion off the returned surface velocities.
RigidMotion solve_rigid(const sh::ShVector& x, int p, const solver::Body& body, double shear,
                        int* iterations = nullptr) {
  kernels::FreeSpaceKernel kernel;
  solver::Discretization d;
  d.p = p;
  d.q_smooth = d.q_singular = 2 * p;
  solver::VelocitySolver vs(kernel, {shear}, d, PETSC_COMM_SELF);
  const sh::ShVector zero{sh::ShCoeffs(p), sh::ShCoeffs(p), sh::ShCoeffs(p)};
  const kernels::Points u = vs.solve({x}, {zero}, std::vector<solver::Body>{body})[0];
  if (iterations) *iterations = vs.last_iterations();
  sh::ShTransform tr(p);
  const surface::Surface s(tr, x);
  const sh::GridField w = tr.grid().weights() * s.area_element();
  const double A = s.area();
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), U = Eigen::Vector3d::Zero(), T = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) c[k] = s.integrate(s.position()[k]) / A;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (Eigen::Index j = 0; j < u.rows(); ++j) {
    const Eigen::Vector3d r = Eigen::Vector3d(s.position()[0](j), s.position()[1](j), s.position()[2](j)) - c;
    U += w(j) * u.row(j).transpose();
    T += w(j) * r.cross(u.row(j).transpose());
    M += w(j) * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  U /= A;
  const Eigen::Vector3d Om = M.inverse() * T;
  double res = 0;
  for (Eigen::Index j = 0; j < u.rows(); ++j) {
    const Eigen::Vector3d r = Eigen::Vector3d(s.position()[0](j), s.position()[1](j), s.position()[2](j)) - c;
    res = std::max(res, (u.row(j).transpose() - U - Om.cross(r)).norm());
  }
  return {U, Om, res};
}
}  // namespace

TEST_CASE("Rigid sphere: Stokes drag and torque to 1e-10 at p = 16", "[solver]") {
  const int p = 16;
  const double a = 0.8;
  const Eigen::Vector3d F(1.0, -2.0, 0.5), L(0.3, 0.2, -1.0);
  const sh::ShVector x = shapes::sphere(p, a, Eigen::Vector3d(0.1, 0.2, -0.3));
  const RigidMotion tr = solve_rigid(x, p, solver::Body::rigid_particle(F, Eigen::Vector3d::Zero()), 0.0);
  CHECK((tr.U - F / (6 * pi * a)).norm() < 1e-10);
  CHECK(tr.Omega.norm() < 1e-10);
  const RigidMotion rot = solve_rigid(x, p, solver::Body::rigid_particle(Eigen::Vector3d::Zero(), L), 0.0);
  CHECK((rot.Omega - L / (8 * pi * a * a * a)).norm() < 1e-10);
  CHECK(rot.U.norm() < 1e-10);
  CHECK(tr.residual < 1e-12);  // the returned velocity is a rigid motion
}

TEST_CASE("Free rigid sphere in shear translates with the flow and rotates at -gamma_dot/2", "[solver]") {
  const int p = 12;
  const sh::ShVector x = shapes::sphere(p, 1.0, Eigen::Vector3d(0.3, 0.0, 0.0));
  const RigidMotion m = solve_rigid(x, p, solver::Body::rigid_particle(), 1.0);
  CHECK((m.U - Eigen::Vector3d(0, 0, 0.3)).norm() < 1e-10);
  CHECK((m.Omega - Eigen::Vector3d(0, -0.5, 0)).norm() < 1e-10);
}

TEST_CASE("Rigid prolate spheroid in shear: Jeffery's rotation rates, GMRES bounded in p", "[solver][validation]") {
  const double r = 2.0;  // axes (1, 1, 2)
  std::vector<int> its;
  for (int p : {8, 12, 16}) {
    int it = 0;
    // axis along the flow (z): Omega_y = -1/(r^2 + 1)
    const RigidMotion along =
        solve_rigid(shapes::ellipsoid(p, 1.0, 1.0, r), p, solver::Body::rigid_particle(), 1.0, &it);
    its.push_back(it);
    // axis along the gradient (x): Omega_y = -r^2/(r^2 + 1)
    const RigidMotion across = solve_rigid(shapes::ellipsoid(p, r, 1.0, 1.0), p, solver::Body::rigid_particle(), 1.0);
    INFO("p = " << p << ": Omega_y = " << along.Omega.y() << ", " << across.Omega.y() << "; iterations " << it);
    if (p == 16) {
      CHECK(along.Omega.y() == Approx(-1.0 / (r * r + 1)).epsilon(1e-6));
      CHECK(across.Omega.y() == Approx(-r * r / (r * r + 1)).epsilon(1e-6));
      CHECK(along.U.norm() < 1e-8);
    }
  }
  // an ellipsoid in a linear flow is solved in one or two iterations (its double layer maps linear
  // densities to linear fields); a non-ellipsoidal body shows the second-kind behaviour:
  CHECK(its[2] <= its[0] + 2);
  std::vector<int> its_rbc;
  for (int p : {8, 12, 16}) {
    int it = 0;
    solve_rigid(shapes::smoothly_deformed(shapes::rbc_reference(p, 0.64), 0.1), p, solver::Body::rigid_particle(), 1.0,
                &it);
    its_rbc.push_back(it);
  }
  INFO("rigid deformed RBC: iterations " << its_rbc[0] << ", " << its_rbc[1] << ", " << its_rbc[2]);
  // measured 49, 49, 49: flat in p; the flat RBC has double-layer eigenvalues near -1/2, which is
  // what sets the count (thin bodies converge more slowly at any resolution)
  CHECK(its_rbc[0] > 2);
  CHECK(its_rbc[2] <= its_rbc[0] + 3);
  CHECK(its_rbc[2] <= 100);
}
