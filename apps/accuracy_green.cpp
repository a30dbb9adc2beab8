// bics accuracy green
//
// What the tabulated two-wall kernel costs and how accurate it is. For requested tolerances
// 1e-4, 1e-6, 1e-8, 1e-10 (down to --tolmin): the table size and build time, nanoseconds per
// tensor evaluation (value, as the single layer uses it) next to the free-space Stokeslet's (pairs
// within 2.8 W laterally, and pairs 2 ... 5 W apart: ns-per-tensor-far), and
// the measured maximum relative error of G and of its stress kernel against the exact evaluator
// over N random pairs in the gap (a third of them laterally far apart, a quarter with the target
// and a quarter with the source within 0.01 ... 0.05 W of a wall).
#include <chrono>
#include <cmath>
#include <random>
#include <string>

#include "bics/kernels/two_wall.hpp"
#include "bics/util/error.hpp"
#include "table.hpp"

namespace bics::app {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int accuracy_green(const Args& args) {
  bool csv = false;
  int pairs = 200;
  double W = 3.0, tolmin = 1e-10;
  CommandLine cl("accuracy green",
                 "What the tabulated two-wall kernel costs and how accurate it is: for tolerances 1e-4 ... --tolmin "
                 "the table's size and build time, nanoseconds per tensor next to the free-space Stokeslet's, and "
                 "the largest relative error of G and of its stress kernel against the exact evaluator over N "
                 "random pairs in the gap.");
  cl->add_flag("--csv", csv, "machine-readable output: the columns case,quantity,param,value,error,seconds");
  cl->add_option("--pairs", pairs, "random pairs of points")
      ->type_name("N")
      ->capture_default_str()
      ->check(whole_in(10, 100000));
  cl->add_option("--gap", W, "the gap W (R)")->type_name("W")->capture_default_str()->check(number_in(0, 1e3, true));
  cl->add_option("--tolmin", tolmin, "the smallest tolerance")
      ->type_name("T")
      ->capture_default_str()
      ->check(number_in(1e-11, 1e-4));
  if (!cl.parse(args)) return 0;

  // the random pairs and their exact kernels (computed once)
  const kernels::TwoWallKernel exact(W);
  std::mt19937 gen(2024);
  std::uniform_real_distribution<double> U(-0.49, 0.49), u01(0.0, 1.0), L(-1.0, 1.0);
  std::vector<Eigen::Vector3d> xs, ys;
  std::vector<Eigen::Matrix3d> ge;
  std::vector<std::array<Eigen::Matrix3d, 3>> te;
  const auto t_exact = std::chrono::steady_clock::now();
  for (int i = 0; i < pairs; ++i) {
    const double lat = (i % 3 == 0 ? 3.0 : 0.7) * W;
    Eigen::Vector3d x(W * U(gen), lat * L(gen), lat * L(gen)), y(W * U(gen), lat * L(gen), lat * L(gen));
    auto near_wall = [&]() { return (0.5 * W - W * (0.01 + 0.04 * u01(gen))) * (L(gen) > 0 ? 1 : -1); };
    if (i % 4 == 1) x[0] = near_wall();
    if (i % 4 == 2) y[0] = near_wall();
    xs.push_back(x);
    ys.push_back(y);
    ge.push_back(exact.tensor(x, y, false));
    te.push_back(exact.stress(y, x, false));
  }
  const double exact_seconds = seconds_since(t_exact) / (2 * pairs);

  AccuracyTable table(csv);
  // the free-space Stokeslet for reference
  // timing pairs: all pairs among 1000 points in a box W x 2W x 2W, and pairs at lateral distances
  // 2W ... 5W (where the table is read with its smaller far stencils)
  std::vector<Eigen::Vector3d> pts(1000), far_a(1000), far_b(1000);
  for (auto& p : pts) p = Eigen::Vector3d(0.9 * W * U(gen), W * L(gen), W * L(gen));
  for (std::size_t i = 0; i < far_a.size(); ++i) {
    const double r = W * (2.0 + 3.0 * u01(gen)), a = 2.0 * M_PI * u01(gen);
    far_a[i] = Eigen::Vector3d(0.9 * W * U(gen), 0.0, 0.0);
    far_b[i] = Eigen::Vector3d(0.9 * W * U(gen), r * std::cos(a), r * std::sin(a));
  }
  auto time_per = [&](auto&& f, bool far = false) {
    Eigen::Matrix3d acc = Eigen::Matrix3d::Zero();
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < pts.size(); ++i)
      for (std::size_t j = 1; j <= 100; ++j)
        acc += far ? f(far_a[(i + j) % far_a.size()], far_b[i]) : f(pts[i], pts[(i + j) % pts.size()]);
    const double s = seconds_since(t0) / (100.0 * double(pts.size()));
    if (!std::isfinite(acc.sum())) throw Error("non-finite kernel values in the timing loop");
    return s;
  };
  const double ns_free = 1e9 * time_per([](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
                           const Eigen::Vector3d r = x - y;
                           const double d = r.norm();
                           return Eigen::Matrix3d(Eigen::Matrix3d::Identity() / d + r * r.transpose() / (d * d * d));
                         });
  table.add({"free-space", "ns-per-tensor", 0, ns_free, 0.0, ns_free * 1e-9});
  table.add({"two-wall-exact", "ns-per-tensor", 0, exact_seconds * 1e9, 0.0, exact_seconds});
  for (double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    if (tol < tolmin * 0.999) break;
    kernels::TwoWallTable::Options o;
    o.tol = tol;
    const kernels::TwoWallKernel fast(W, o);
    double eg = 0, et = 0;
    for (int i = 0; i < pairs; ++i) {
      const Eigen::Matrix3d gf = fast.tensor(xs[i], ys[i], false);
      eg = std::max(eg, (gf - ge[i]).cwiseAbs().maxCoeff() / ge[i].cwiseAbs().maxCoeff());
      const auto tf = fast.stress(ys[i], xs[i], false);
      double d = 0, m = 0;
      for (int a = 0; a < 3; ++a) {
        d = std::max(d, (tf[a] - te[i][a]).cwiseAbs().maxCoeff());
        m = std::max(m, te[i][a].cwiseAbs().maxCoeff());
      }
      et = std::max(et, d / m);
    }
    const auto G = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) { return fast.tensor(x, y, true); };
    const double ns = 1e9 * time_per(G), ns_far = 1e9 * time_per(G, true);
    const std::string c = "two-wall-fast";
    const auto* t = fast.table();
    table.add({c, "table-nodes", tol, double(t->nodes()), eg, t->build_seconds()});
    table.add({c, "table-MB", tol, double(t->bytes()) / 1048576.0, eg, t->build_seconds()});
    table.add({c, "ns-per-tensor", tol, ns, eg, ns * 1e-9});
    table.add({c, "ns-per-tensor/free", tol, ns / ns_free, eg, ns * 1e-9});
    table.add({c, "ns-per-tensor-far", tol, ns_far, eg, ns_far * 1e-9});
    table.add({c, "stress-error", tol, et, et, 0.0});
  }
  return 0;
}

}  // namespace bics::app
