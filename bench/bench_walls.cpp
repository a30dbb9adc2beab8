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
#include "bics/scene/build.hpp"
#include "bics/scene/scene.hpp"
#include "bics/surface/shapes.hpp"

using namespace bics;

namespace {
// the default scene at order p, with its walls and box (walls) or in unbounded shear
std::string scene_text(int p, bool walls) {
  std::ifstream in(BICS_SOURCE_DIR "/data/scenes/default.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = std::regex_replace(ss.str(), std::regex("\np = [0-9]+"), "\np = " + std::to_string(p));
  if (!walls) {
    const auto a = t.find("[domain]"), b = t.find("[flow]");
    t.erase(a, b - a);
    t = std::regex_replace(t, std::regex("\nkernel_tol = [^\n]*"), "");  // a key of the wall kernel
  }
  return t;
}

struct Setup {
  scene::RunModel rm;
  std::vector<sh::ShVector> shapes;
};

// one setup per (p, walls), made on first use and kept (building the wall kernel's table is not
// what is measured)
Setup& setup(int p, bool walls) {
  static std::map<std::pair<int, bool>, std::unique_ptr<Setup>> cache;
  auto& s = cache[{p, walls}];
  if (!s) {
    s = std::make_unique<Setup>();
    const scene::Scene sc = scene::parse_scene(scene_text(p, walls), walls ? "default (walls, box)" : "default (no walls)");
    s->rm = scene::build(sc, PETSC_COMM_WORLD);
    for (const auto& x : s->rm.initial) s->shapes.push_back(surface::shapes::smoothly_deformed(x, 0.05));
  }
  return *s;
}

void BM_Velocity(benchmark::State& st) {
  const int p = int(st.range(0));
  const bool walls = st.range(1) != 0;
  Setup& s = setup(p, walls);
  for (auto _ : st) benchmark::DoNotOptimize(s.rm.model->velocity(s.shapes));
  st.SetLabel(walls ? "walls W=3, box 18x36" : "no walls");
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
  static const kernels::PeriodicTwoWallKernel k(3.0, kernels::TwoWallTable::Options{1e-6, "", MPI_COMM_SELF}, 18.0, 36.0);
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
}  // namespace

BENCHMARK(BM_SmoothNearestImage);
BENCHMARK(BM_PeriodicPart);
BENCHMARK(BM_FreeSpaceStokeslet);
BENCHMARK(BM_Velocity)->ArgsProduct({{6, 8, 12}, {1, 0}})->ArgNames({"p", "walls"})->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) { return run_benchmarks(argc, argv); }
