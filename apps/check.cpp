// bics check SCENE: parse and validate a scene, print the resolved parameters, the dimensionless
// groups and the active effects. Exit status 0 (valid) or 1; writes nothing.
#include <petscsys.h>

#include <cstdio>

#include "bics/scene/scene.hpp"
#include "bics/util/error.hpp"
#include "commands.hpp"

namespace bics::app {

int check(const Args& args) {
  require(!args.empty() && args[0].rfind("-", 0) != 0, "usage: bics check SCENE.toml");
  const scene::Scene s = scene::load_scene(args[0]);
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (rank == 0) std::printf("%sscene is valid\n", scene::describe(s).c_str());
  return 0;
}

}  // namespace bics::app
