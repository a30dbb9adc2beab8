// Many cells: one velocity evaluation of N capsules at random on the mid-plane between walls
// W = 3R in a square periodic box at a fixed area fraction (N pi R^2/L^2 = pi/36, L = 6 sqrt(N)),
// p = 6, kernel tolerance 1e-6, the spectral smooth wall part, the cells slightly deformed so that
// they carry loads; with the single layer's pair cutoff (the default) and without it (every pair of
// cells summed directly). Reported per cell (the counter s_per_cell). docs/performance.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "bics/scene/build.hpp"
#include "bics/scene/scene.hpp"
#include "bics/surface/shapes.hpp"
#include "petsc_main.hpp"

using namespace bics;

namespace {
std::string scene_text(int n, bool cutoff) {
  const double L = 6.0 * std::sqrt(double(n));
  return "[domain]\nwalls = \"two\"\ngap = 3.0\nlateral = \"periodic\"\nbox = [" + std::to_string(L) + ", " +
         std::to_string(L) +
         "]\n[[cell]]\nmodel = \"capsule\"\nreduced_volume = 0.98\nlaw = \"neo-hookean\"\nCa = 0.15\n"
         "[placement]\ncount = " +
         std::to_string(n) +
         "\nseed = 1\n[numerics]\np = 6\nkernel_tol = 1e-6\n"
         "wall_smooth = \"spectral\"\npair_cutoff = " +
         (cutoff ? "true" : "false") + "\n";
}

struct Setup {
  scene::RunModel rm;
  std::vector<sh::ShVector> shapes;
};

Setup& setup(int n, bool cutoff) {
  static std::map<std::pair<int, bool>, std::unique_ptr<Setup>> cache;
  auto& s = cache[{n, cutoff}];
  if (!s) {
    s = std::make_unique<Setup>();
    const scene::Scene sc = scene::parse_scene(scene_text(n, cutoff), "many capsules");
    s->rm = scene::build(sc, PETSC_COMM_WORLD);
    for (const auto& x : s->rm.initial) s->shapes.push_back(surface::shapes::smoothly_deformed(x, 0.05));
  }
  return *s;
}

void BM_ManyCells(benchmark::State& st) {
  const int n = int(st.range(0));
  const bool cutoff = st.range(1) != 0;
  Setup& s = setup(n, cutoff);
  for (auto _ : st) benchmark::DoNotOptimize(s.rm.model->velocity(s.shapes));
  st.counters["s_per_cell"] =
      benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.SetLabel(std::string("capsules, area fraction pi/36, W=3, p=6, ") + (cutoff ? "pair cutoff" : "all pairs"));
}
}  // namespace

BENCHMARK(BM_ManyCells)
    ->ArgsProduct({{4, 8, 16, 32, 64}, {1, 0}})
    ->ArgNames({"cells", "cutoff"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

int main(int argc, char** argv) { return run_benchmarks(argc, argv); }
