// bics check SCENE: parse and validate a scene, print the resolved parameters, the dimensionless
// groups and the active effects, and check the paths a run would write (its output directory,
// -o DIR or the default out/<scene>, and the kernel cache). Exit status 0 (valid) or 1; writes nothing.
#include <petscsys.h>

#include <cstdio>
#include <filesystem>

#include "bics/io/paths.hpp"
#include "bics/scene/scene.hpp"
#include "bics/util/error.hpp"
#include "cli.hpp"

namespace bics::app {

int check(const Args& args) {
  std::string path, out_dir;
  CommandLine cl("check",
                 "Parses and validates SCENE, prints the resolved parameters, the dimensionless groups and the "
                 "effects a run would compute, and checks the paths a run would write: its output directory and "
                 "numerics.kernel_cache.",
                 "Writes nothing; exit status 0 for a valid scene, 1 otherwise.");
  cl->add_option("SCENE", path, "the scene (TOML, docs/user-guide.md)")->required();
  cl->add_option("-o,--output", out_dir, "the output directory a run would write (default out/<scene name>)")
      ->type_name("DIR");
  if (!cl.parse(args)) return 0;
  const scene::Scene s = scene::load_scene(path);
  // the paths a run of it would write: its output directory (-o, or the default) and kernel cache
  if (out_dir.empty()) out_dir = "out/" + std::filesystem::path(path).stem().string();
  io::check_output_directory(out_dir, "-o");
  if (!s.numerics.kernel_cache.empty() && s.walls == scene::Walls::two) io::check_cache_file(s.numerics.kernel_cache);
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (rank == 0) std::printf("%sscene is valid\n", scene::describe(s).c_str());
  return 0;
}

}  // namespace bics::app
