// GmresSolver: one Mat and KSP for any number of solves, with new operators and right-hand sides;
// right preconditioning; a preconditioned solver refuses a solve without its preconditioner.
#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "bics/solver/krylov.hpp"
#include "bics/util/error.hpp"

using namespace bics;
using Catch::Contains;

TEST_CASE("GmresSolver: repeated solves with new operators are exact, preconditioned or not", "[solver]") {
  const int n = 40;
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) * 3.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) += 0.5 * std::sin(1.3 * i + 0.7 * j) / (1.0 + std::abs(i - j));
  const Eigen::MatrixXd B = A + 0.2 * Eigen::MatrixXd::Identity(n, n);
  auto map = [](const Eigen::MatrixXd& M) {
    return solver::LinearMap([&M](const double* in, double* out) {
      Eigen::Map<Eigen::VectorXd>(out, M.rows()) = M * Eigen::Map<const Eigen::VectorXd>(in, M.cols());
    });
  };
  for (bool pre : {false, true}) {
    solver::GmresSolver g(PETSC_COMM_SELF, "bics_test_", n, pre, 1e-12, 200);
    const Eigen::PartialPivLU<Eigen::MatrixXd> luA(A), luB(B);
    const solver::LinearMap inverse_A = [&](const double* in, double* out) {  // exact: one iteration
      Eigen::Map<Eigen::VectorXd>(out, n) = luA.solve(Eigen::Map<const Eigen::VectorXd>(in, n));
    };
    const solver::LinearMap diag = [&](const double* in, double* out) {  // Jacobi
      for (int i = 0; i < n; ++i) out[i] = in[i] / B(i, i);
    };
    for (int k = 0; k < 3; ++k) {
      const Eigen::MatrixXd& M = k == 1 ? B : A;
      std::vector<double> b(n), x(n, 0.0);
      for (int i = 0; i < n; ++i) b[i] = std::cos(0.3 * i + k);
      const solver::KrylovResult r = g.solve(map(M), b, x, pre ? (k == 1 ? &diag : &inverse_A) : nullptr);
      REQUIRE(r.converged);
      const Eigen::VectorXd want = (k == 1 ? luB : luA).solve(Eigen::Map<const Eigen::VectorXd>(b.data(), n));
      CHECK((Eigen::Map<const Eigen::VectorXd>(x.data(), n) - want).norm() < 1e-10 * want.norm());
      if (pre && k != 1) CHECK(r.iterations <= 2);  // the exact inverse as preconditioner
    }
  }
  solver::GmresSolver g(PETSC_COMM_SELF, "bics_test_", n, true, 1e-12, 200);
  std::vector<double> b(n, 1.0), x(n, 0.0);
  CHECK_THROWS_WITH(g.solve(map(A), b, x), Contains("needs its preconditioner"));
  std::vector<double> short_b(n - 1, 1.0);
  CHECK_THROWS_WITH(g.solve(map(A), short_b, x), Contains("the solver's size"));
}
