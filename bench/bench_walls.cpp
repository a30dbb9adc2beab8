// What the walls cost: one velocity evaluation of the default scene (data/scenes/default.toml:
// two capsules between walls W = 3 in the periodic box 18 x 36) against the same cells in
// unbounded shear, at p = 6, 8, 12. The capsules are deformed a little so that their loads are
// not zero (a cell without load contributes no single layer). The kernel table is built before
// the timing; docs/performance.md keeps the figures and their ratio. Also the cost per pair of
// points of the periodic two-wall kernel's smooth part, split into its two pieces.
//   build/release/bench/bench_walls [--benchmark_format=csv]
#include "petsc_main.hpp"

#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <regex>
#include <sstream>

#include "bics/kernels/two_wall.hpp"
#include "bics/kernels/two_wall_spectral.hpp"
#include "bics/scene/build.hpp"
#include "bics/scene/scene.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;

namespace {
// the default scene at order p, with its walls and box (walls; spectral: the smooth wall part by
// its Ewald-type split) or in unbounded shear
std::string scene_text(int p, bool walls, bool spectral = false) {
  std::ifstream in(BICS_SOURCE_DIR "/data/scenes/default.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = std::regex_replace(ss.str(), std::regex("\np = [0-9]+"), "\np = " + std::to_string(p));
  if (!walls) {
    const auto a = t.find("[domain]"), b = t.find("[flow]");
    t.erase(a, b - a);
    t = std::regex_replace(t, std::regex("\nkernel_tol = [^\n]*"), "");  // a key of the wall kernel
  }
  if (walls)
    t = std::regex_replace(t, std::regex("\nkernel_tol = "),
                           std::string("\nwall_smooth = \"") + (spectral ? "spectral" : "table") + "\"\nkernel_tol = ");
  return t;
}

struct Setup {
  scene::RunModel rm;
  std::vector<sh::ShVector> shapes;
};

// one setup per (p, walls), made on first use and kept (building the wall kernel's table is not
// what is measured); walls: 0 none, 1 with the table's smooth part, 2 with the spectral one
Setup& setup(int p, int walls) {
  static std::map<std::pair<int, int>, std::unique_ptr<Setup>> cache;
  auto& s = cache[{p, walls}];
  if (!s) {
    s = std::make_unique<Setup>();
    const scene::Scene sc =
        scene::parse_scene(scene_text(p, walls > 0, walls == 2), walls ? "default (walls, box)" : "default (no walls)");
    s->rm = scene::build(sc, PETSC_COMM_WORLD);
    for (const auto& x : s->rm.initial) s->shapes.push_back(surface::shapes::smoothly_deformed(x, 0.05));
  }
  return *s;
}

void BM_Velocity(benchmark::State& st) {
  const int p = int(st.range(0));
  const int walls = int(st.range(1));
  Setup& s = setup(p, walls);
  for (auto _ : st) benchmark::DoNotOptimize(s.rm.model->velocity(s.shapes));
  st.SetLabel(walls == 2 ? "walls W=3, box 18x36, spectral smooth part" : walls ? "walls W=3, box 18x36" : "no walls");
}
// The two parts of the periodic smooth kernel for one pair of points, W = 3, box 18 x 36,
// tolerance 1e-6: the base kernel's smooth part of the nearest image (the three-variable table)
// and periodic_part (the Hele-Shaw lattice sum and G minus Hele-Shaw of the other images within
// rho_c). Pairs of the default scene's kind: both points in |x| < 1.4, laterally up to 11 apart.
struct Pairs {
  std::vector<Eigen::Vector3d> x, y;
};
const Pairs& pairs() {
  static Pairs p = [] {
    Pairs q;
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> h(-1.4, 1.4), l(-5.5, 5.5);
    for (int i = 0; i < 4096; ++i) {
      q.x.emplace_back(h(gen), l(gen), l(gen));
      q.y.emplace_back(h(gen), l(gen), l(gen));
    }
    return q;
  }();
  return p;
}
const kernels::PeriodicTwoWallKernel& periodic_kernel() {
  static const kernels::PeriodicTwoWallKernel k(3.0, kernels::TwoWallTable::Options{1e-6, "", MPI_COMM_SELF}, 18.0,
                                                36.0);
  return k;
}

void BM_SmoothNearestImage(benchmark::State& st) {
  const kernels::PeriodicTwoWallKernel& k = periodic_kernel();
  const kernels::TwoWallKernel base(3.0, kernels::TwoWallTable::Options{1e-6, "", MPI_COMM_SELF});
  const Pairs& q = pairs();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(base.smooth_tensor(q.x[i], q.y[i]));
    i = (i + 1) % q.x.size();
  }
  (void)k;
  st.SetLabel("ns per pair: the nearest image's smooth part (table)");
}
void BM_PeriodicPart(benchmark::State& st) {
  const kernels::PeriodicTwoWallKernel& k = periodic_kernel();
  const Pairs& q = pairs();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(k.periodic().periodic_part(q.x[i], q.y[i]));
    i = (i + 1) % q.x.size();
  }
  st.SetLabel("ns per pair: the other images (lattice sum and near-image corrections)");
}
void BM_FreeSpaceStokeslet(benchmark::State& st) {
  const Pairs& q = pairs();
  std::size_t i = 0;
  for (auto _ : st) {
    const Eigen::Vector3d r = q.x[i] - q.y[i];
    const double r2 = r.squaredNorm(), ri = 1.0 / std::sqrt(r2);
    benchmark::DoNotOptimize(Eigen::Matrix3d(ri * Eigen::Matrix3d::Identity() + ri * ri * ri * r * r.transpose()));
    i = (i + 1) % q.x.size();
  }
  st.SetLabel("ns per pair: the free-space Stokeslet tensor, for scale");
}
// The smooth part summed over all pairs of the points of two cells (n points each: the order-p grid
// sizes 98, 162, 338 of p = 6, 8, 12; two clusters of radius 1 on the mid-plane 5.6 apart, W = 3,
// box 18 x 36, tolerance 1e-6): the table pair by pair (PeriodicTwoWallKernel::smooth_stokeslet)
// against the Ewald-type split's fast sum (TwoWallSpectralSum: Chebyshev nodes across the gap,
// non-uniform FFT along the walls, and the near image's D^F pair by pair).
struct Cloud {
  kernels::Points x, q;
};
const Cloud& cloud(int n) {
  static std::map<int, Cloud> c;
  auto it = c.find(n);
  if (it != c.end()) return it->second;
  Cloud k{kernels::Points(2 * n, 3), kernels::Points(2 * n, 3)};
  std::mt19937_64 gen(11);
  std::normal_distribution<double> g;
  for (int i = 0; i < 2 * n; ++i) {
    Eigen::Vector3d d(g(gen), g(gen), g(gen));
    d.normalize();
    k.x.row(i) = Eigen::Vector3d(0.9 * d[0], d[1], (i < n ? -2.8 : 2.8) + d[2]).transpose();
    k.q.row(i) = Eigen::Vector3d(g(gen), g(gen), g(gen)).transpose();
  }
  return c.emplace(n, k).first->second;
}
const kernels::TwoWallSpectralSum& spectral_sum() {
  static const kernels::TwoWallSpectral sp(3.0, 18.0, 36.0, kernels::TwoWallSpectral::Options{1e-6, 0.0});
  static const kernels::TwoWallSpectralSum sum(sp, 1e-6);
  return sum;
}
void BM_SmoothSum(benchmark::State& st) {
  const int n = int(st.range(0));
  const bool spectral = st.range(1) != 0;
  const Cloud& c = cloud(n);
  kernels::Points u = kernels::Points::Zero(2 * n, 3);
  if (spectral) {
    const kernels::TwoWallSpectralSum& sum = spectral_sum();
    for (auto _ : st) {
      sum.add_periodic(c.x, c.x, c.q, u);
      sum.subtract_near(c.x, c.x, c.q, u);
      benchmark::DoNotOptimize(u.data());
    }
  } else {
    const kernels::PeriodicTwoWallKernel& k = periodic_kernel();
    for (auto _ : st) {
      k.smooth_stokeslet(c.x, c.x, c.q, u);
      benchmark::DoNotOptimize(u.data());
    }
  }
  st.SetLabel(spectral ? "spectral split, fast sum" : "table, pair by pair");
}
}  // namespace

BENCHMARK(BM_SmoothNearestImage);
BENCHMARK(BM_PeriodicPart);
BENCHMARK(BM_FreeSpaceStokeslet);
BENCHMARK(BM_SmoothSum)
    ->ArgsProduct({{98, 162, 338}, {0, 1}})
    ->ArgNames({"n", "spectral"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Velocity)->ArgsProduct({{6, 8, 12}, {1, 2, 0}})->ArgNames({"p", "walls"})->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) { return run_benchmarks(argc, argv); }
