// Cost of the SH transforms, rotations and geometry evaluation versus p.
//   build/release/bench/bench_sh [--benchmark_format=csv]
// docs/method-sh-surfaces.md quotes the fitted cost exponents (scripts/bench_exponents.py).
#include "petsc_main.hpp"

#include "bics/sh/rotation.hpp"
#include "bics/surface/shapes.hpp"
#include "bics/surface/surface.hpp"

using namespace bics;

static void BM_Analyze(benchmark::State& st) {
  const int p = int(st.range(0));
  sh::ShTransform tr(p);
  const sh::GridField f = tr.synthesize(surface::shapes::rbc_reference(p, 0.64)[2]);
  for (auto _ : st) benchmark::DoNotOptimize(tr.analyze(f));
  st.SetComplexityN(p);
}
static void BM_Synthesize(benchmark::State& st) {
  const int p = int(st.range(0));
  sh::ShTransform tr(p);
  const sh::ShCoeffs c = surface::shapes::rbc_reference(p, 0.64)[2];
  for (auto _ : st) benchmark::DoNotOptimize(tr.synthesize(c));
  st.SetComplexityN(p);
}
static void BM_Geometry(benchmark::State& st) {
  const int p = int(st.range(0));
  sh::ShTransform tr(p);
  const sh::ShVector x = surface::shapes::rbc_reference(p, 0.64);
  for (auto _ : st) {
    surface::Surface s(tr, x);
    benchmark::DoNotOptimize(s.mean_curvature().data());
  }
  st.SetComplexityN(p);
}
static void BM_LatitudeRotation(benchmark::State& st) {
  // rotated values of one field for all targets of one latitude (precomputation excluded)
  const int p = int(st.range(0));
  sh::ShTransform tr(p);
  const sh::ShCoeffs c = surface::shapes::rbc_reference(p, 0.64)[2];
  sh::LatitudeRotation rot(tr.grid(), p, tr.grid().theta(p / 2), tr.grid().nlon());
  std::vector<sh::GridField> g;
  for (auto _ : st) {
    rot.values(c, g);
    benchmark::DoNotOptimize(g.data());
  }
  st.SetComplexityN(p);
}

BENCHMARK(BM_Analyze)->RangeMultiplier(2)->Range(8, 64)->Complexity();
BENCHMARK(BM_Synthesize)->RangeMultiplier(2)->Range(8, 64)->Complexity();
BENCHMARK(BM_Geometry)->RangeMultiplier(2)->Range(8, 64)->Complexity();
BENCHMARK(BM_LatitudeRotation)->RangeMultiplier(2)->Range(8, 32)->Complexity();

int main(int argc, char** argv) { return run_benchmarks(argc, argv); }
