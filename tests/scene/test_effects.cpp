// "Simulate only the effects a scene calls for": a term that is off is not evaluated, and switching
// an effect off explicitly gives bit-identical results to a scene that never mentions it.
#include <catch2/catch.hpp>

#include "bics/scene/build.hpp"
#include "bics/util/log.hpp"

using namespace bics;

namespace {
std::vector<sh::ShVector> advance(const std::string& text, int steps) {
  const scene::Scene s = scene::parse_scene(text, "effects.toml");
  scene::RunModel m = scene::build(s, PETSC_COMM_SELF);
  solver::Simulation sim(*m.model, m.initial, scene::simulation_options(s));
  for (int k = 0; k < steps; ++k) sim.step();
  return sim.shapes();
}
bool identical(const std::vector<sh::ShVector>& a, const std::vector<sh::ShVector>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (a[i][c].c != b[i][c].c) return false;
  return true;
}
const std::string numerics = "[numerics]\np = 6\ndt = 0.005\n";
}  // namespace

TEST_CASE("Effects switched off explicitly give bit-identical results", "[scene]") {
  const std::string cell = "[[cell]]\nmodel = \"capsule\"\nCa = 0.2\n";
  const auto plain = advance(numerics + cell, 3);
  CHECK(identical(plain, advance(numerics + cell + "bending = 0.0\nviscosity_ratio = 1.0\n", 3)));
  CHECK(identical(plain, advance("[domain]\nwalls = \"none\"\nlateral = \"unbounded\"\n" + numerics + cell, 3)));
  CHECK_FALSE(identical(plain, advance(numerics + cell + "bending = 0.05\n", 3)));  // and on is not the same
}

TEST_CASE("Terms a scene does not need are never evaluated", "[scene]") {
  const std::string one = numerics + "[[cell]]\nmodel = \"drop\"\nCa = 0.1\n";
  const int gm = log::count("GMRES"), kf = log::count("KernelFreeSpace"), kw = log::count("KernelOneWall");
  const int k2 = log::count("KernelTwoWall"), k2t = log::count("KernelTwoWallTable");
  const int skalak = log::count("MembraneSkalak"), bend = log::count("MembraneBending");
  advance(one, 2);
  CHECK(log::count("GMRES") == gm);            // lambda = 1: no linear solve
  CHECK(log::count("KernelFreeSpace") == kf);  // one cell: no cell-cell interaction
  CHECK(log::count("KernelOneWall") == kw);    // no walls: no wall kernel
  CHECK(log::count("KernelTwoWall") == k2);
  CHECK(log::count("KernelTwoWallTable") == k2t);  // and no table built
  CHECK(log::count("MembraneSkalak") == skalak);   // a drop has no elastic membrane
  CHECK(log::count("MembraneBending") == bend);
  // and they are evaluated when asked for
  advance(
      numerics +
          "[domain]\nwalls = \"one\"\n[[cell]]\nmodel = \"drop\"\nCa = 0.1\nviscosity_ratio = 2.0\ncenter = [2, 0, 0]\n"
          "[[cell]]\nmodel = \"capsule\"\nCa = 0.2\nbending = 0.01\ncenter = [2, 0, 3]\n",
      1);
  CHECK(log::count("GMRES") > gm);
  CHECK(log::count("KernelOneWall") > kw);
  CHECK(log::count("MembraneSkalak") > skalak);
  CHECK(log::count("MembraneBending") > bend);
}
