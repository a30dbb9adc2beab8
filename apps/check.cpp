// bics check SCENE: parse and validate a scene, print the resolved parameters, the dimensionless
// groups and the active effects, and check the paths a run would write (its output directory,
// -o DIR or the default out/<scene>, and the kernel cache). Exit status 0 (valid) or 1; writes nothing.
#include <petscsys.h>

#include <cstdio>
#include <filesystem>

#include "bics/scene/scene.hpp"
#include "bics/util/error.hpp"
#include "commands.hpp"
#include "parse.hpp"
#include "paths.hpp"

namespace bics::app {

int check(const Args& args) {
  const std::string usage = "usage: bics check SCENE.toml [-o DIR]";
  std::string path, out_dir;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output") {
      require(i + 1 < args.size(), "-o needs a directory; " + usage);
      out_dir = args[++i];
    } else if (a.rfind("--", 0) == 0)
      throw Error("bics check: unknown option '" + a + "'; " + usage);
    else if (a[0] == '-')
      i += petsc_option(args, i, "bics check") - 1;
    else if (path.empty())
      path = a;
    else
      throw Error("bics check takes one scene (got '" + path + "' and '" + a + "'); " + usage);
  }
  require(!path.empty(), usage);
  const scene::Scene s = scene::load_scene(path);
  // the paths a run of it would write: its output directory (-o, or the default) and kernel cache
  if (out_dir.empty()) out_dir = "out/" + std::filesystem::path(path).stem().string();
  check_output_directory(out_dir, "-o");
  if (!s.numerics.kernel_cache.empty() && s.walls == scene::Walls::two) check_cache_file(s.numerics.kernel_cache);
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (rank == 0) std::printf("%sscene is valid\n", scene::describe(s).c_str());
  return 0;
}

}  // namespace bics::app
