// bics accuracy wall-spectral
//
// The periodic two-wall smooth part (G_per minus the Stokeslet and both Blake images of the
// nearest image) by the Ewald-type split of kernels/two_wall_spectral.hpp, summed mode by mode for
// each pair, against the tabulated evaluator at 1e-10 (TwoWallKernel's smooth part plus
// PeriodicTwoWall's other images; docs/walls.md): for tolerances 1e-4 ... 1e-10 the screening
// parameter xi, the largest wavenumber and the number of modes, the largest error relative to the
// pair's largest component over N pairs (a quarter with a point within 0.01 W of a wall, a quarter
// with both, a quarter across the box's boundary), and the seconds per pair of this direct sum,
// which is the reference for a fast sum over many points, not a fast evaluator itself. Then the
// fast sum (TwoWallSpectralSum) over two cells' worth of points (2 x 162, the order-8 grid; two
// clusters 5.6 apart, one within 0.05 R of a wall): its error against the table's pair-by-pair sum,
// its seconds per sum and setup, the table's seconds for the same sum, and the free-space
// Stokeslet's over the same points (the no-walls row).
#include <chrono>
#include <random>

#include "bics/kernels/two_wall.hpp"
#include "bics/kernels/two_wall_spectral.hpp"
#include "bics/util/error.hpp"
#include "table.hpp"

namespace bics::app {

int accuracy_wall_spectral(const Args& args) {
  bool csv = false;
  int pairs = 24;
  double W = 3.0, Ly = 18.0, Lz = 36.0;
  std::vector<double> box = {Ly, Lz};
  CommandLine cl("accuracy wall-spectral",
                 "The periodic two-wall kernel's smooth part by its Ewald-type split, mode by mode for N pairs, "
                 "against the table at 1e-10: xi, k_max, modes, the largest error, seconds per pair; then the fast "
                 "sum over two cells' worth of points: its error, setup and seconds, next to the table's and the "
                 "free-space Stokeslet's.");
  cl->add_flag("--csv", csv, "machine-readable output: the columns case,quantity,param,value,error,seconds");
  cl->add_option("--pairs", pairs, "pairs of points")->type_name("N")->capture_default_str()->check(whole_in(4, 10000));
  cl->add_option("--gap", W, "the gap W (R)")->type_name("W")->capture_default_str()->check(number_in(1, 20));
  cl->add_option("--box", box, "the periodic box")
      ->type_name("Ly,Lz")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str()
      ->check(number_in(0, 1e4, true));
  if (!cl.parse(args)) return 0;
  Ly = box[0], Lz = box[1];
  require(Ly > 0 && Lz > 0 && 0.5 * std::min(Ly, Lz) > 2.2 + 1e-9,
          "--box: each side must exceed 4.4 R (cells of radius 1.1 and their images kept apart), e.g. 18,36");

  kernels::TwoWallTable::Options to;
  to.tol = 1e-10;
  const kernels::TwoWallKernel base(W, to);
  const kernels::PeriodicTwoWall per(base, Ly, Lz);
  std::mt19937 gen(2026);
  std::uniform_real_distribution<double> U(-1, 1), near(0.49, 0.5);
  std::vector<Eigen::Vector3d> xs, ys;
  std::vector<Eigen::Matrix3d> ref;
  const double sy = 0.3 * Ly, sz = 0.2 * Lz;
  for (int n = 0; n < pairs; ++n) {
    Eigen::Vector3d x(0.49 * W * U(gen), sy * U(gen), sz * U(gen)), y(0.49 * W * U(gen), sy * U(gen), sz * U(gen));
    if (n % 4 == 1) x[0] = (U(gen) < 0 ? -1 : 1) * near(gen) * W;
    if (n % 4 == 2) x[0] = -near(gen) * W, y[0] = (U(gen) < 0 ? -1 : 1) * near(gen) * W;
    if (n % 4 == 3) x[2] = 0.49 * Lz, y[2] = -0.47 * Lz + Lz;  // across z = Lz/2, the nearest image
    xs.push_back(x), ys.push_back(y);
    ref.push_back(base.smooth_tensor(x, y) + per.periodic_part(x, y));
  }
  AccuracyTable table(csv);
  for (double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    kernels::TwoWallSpectral::Options o;
    o.tol = tol;
    const kernels::TwoWallSpectral sp(W, Ly, Lz, o);
    double err = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int n = 0; n < pairs; ++n)
      err =
          std::max(err, (sp.smooth_tensor(xs[n], ys[n]) - ref[n]).cwiseAbs().maxCoeff() / ref[n].cwiseAbs().maxCoeff());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / pairs;
    table.add({"two-wall-spectral", "xi", tol, sp.xi(), err, s});
    table.add({"two-wall-spectral", "k-max", tol, sp.k_max(), err, s});
    table.add({"two-wall-spectral", "modes", tol, double(sp.modes()), err, s});
  }
  // the fast sum over many points against the table's sum
  const int n = 162;
  kernels::Points pts(2 * n, 3), q(2 * n, 3);
  std::normal_distribution<double> g;
  std::mt19937 cloud(7);  // the same points whatever --pairs
  for (int i = 0; i < 2 * n; ++i) {
    Eigen::Vector3d d(g(cloud), g(cloud), g(cloud));
    d.normalize();
    const double cx = i < n ? 0.5 * W - 1.05 : -0.3;
    pts.row(i) = Eigen::Vector3d(cx + d[0], d[1], (i < n ? -2.8 : 2.8) + d[2]).transpose();
    q.row(i) = Eigen::Vector3d(g(cloud), g(cloud), g(cloud)).transpose();
  }
  auto seconds = [](auto&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  kernels::Points usum = kernels::Points::Zero(2 * n, 3);
  const kernels::PeriodicTwoWallKernel tabulated(W, to, Ly, Lz);
  const double t_table = seconds([&] { tabulated.smooth_stokeslet(pts, pts, q, usum); });
  table.add({"two-wall-table", "seconds-per-sum", 1e-10, t_table, 0.0, t_table});
  for (double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    kernels::TwoWallSpectral::Options o;
    o.tol = tol;
    const kernels::TwoWallSpectral sp(W, Ly, Lz, o);
    const kernels::TwoWallSpectralSum sum(sp, tol);
    kernels::Points u = kernels::Points::Zero(2 * n, 3);
    const double t = seconds([&] {
      sum.add_periodic(pts, pts, q, u);
      sum.subtract_near(pts, pts, q, u);
    });
    const double err = (u - usum).cwiseAbs().maxCoeff() / usum.cwiseAbs().maxCoeff();
    table.add({"two-wall-spectral-sum", "seconds-per-sum", tol, t, err, t});
    table.add({"two-wall-spectral-sum", "setup-seconds", tol, sum.setup_seconds(), err, sum.setup_seconds()});
    table.add({"two-wall-spectral-sum", "nodes", tol, double(sum.nodes()), err, t});
  }
  kernels::Points uf = kernels::Points::Zero(2 * n, 3), shifted = pts;
  shifted.col(1).array() += 0.01;  // no coincident points for the singular Stokeslet
  const kernels::FreeSpaceKernel free;
  const double t_free = seconds([&] { free.stokeslet(pts, shifted, q, uf); });
  table.add({"free-space", "seconds-per-sum", 0, t_free, 0.0, t_free});
  return 0;
}

}  // namespace bics::app
