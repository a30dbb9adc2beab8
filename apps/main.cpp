// bics: boundary-integral Stokes flow of deformable cells between two walls.
//
//   bics check data/scenes/capsule-shear.toml   validate a scene, print what it activates
//   bics accuracy surface [--csv]     spectral accuracy and cost of the surface geometry
//   bics accuracy membrane [--csv]    accuracy and cost of the membrane loads
//   bics accuracy quadrature [--csv]  accuracy and cost of the on-surface layer potentials
//   bics accuracy capsule [--csv]     accuracy versus p and dt of a capsule run, cost per step
//   bics accuracy drag [--csv]        a rigid sphere between two walls against the exact drag expansion
//   bics accuracy wall-grid [--csv]   the smooth wall part on coarser grids: velocity change, cost
//   bics green --walls one --source 1,0,0 --target 1.5,0,0.2    the one-wall Green's function
//
// Every subcommand accepts PETSc options (-log_view, -help, ...) after its own arguments.
#include <petscsys.h>

#include <unistd.h>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "bics/util/error.hpp"
#include "bics/util/petsc_env.hpp"
#include "bics/version.hpp"
#include "commands.hpp"
#include "parse.hpp"

namespace {
const char* usage =
    "usage: bics COMMAND [ARGS] [PETSc options]\n"
    "\n"
    "commands:\n"
    "  run SCENE [-o DIR] [--overwrite|--resume|--from CHECKPOINT [--allow-changed KEY,...]] [--max-steps N]\n"
    "                           run a scene: diagnostics.csv, summary.json, checkpoints\n"
    "  check SCENE [-o DIR]     validate a scene and the paths a run writes, print its parameters and active effects\n"
    "  pair [-o DIR] [--model capsule|rbc|rigid] [--gaps W1,...] [--box Ly,Lz] [--t-max T]\n"
    "                           pair interaction between two walls until dZ is stationary\n"
    "  probe SCENE [--state FILE] --at x,y,z | --line x,y,z:x,y,z:N [--radius R] [-o FILE]\n"
    "                           the flow of the scene's cells at points (CSV)\n"
    "  probe SCENE [--state FILE] --cell-velocities [--cells I,J,...|none]\n"
    "                           each cell's velocity, from some cells' loads only (CSV)\n"
    "  accuracy STUDY [--csv]   error-versus-cost tables; STUDY: surface, membrane,\n"
    "                           quadrature, capsule, green, drag, wall-grid\n"
    "  study SCENE --vary KEY=V1,V2,... --observe OBS[,...] [--set KEY=V] [-o DIR] [--jobs N]\n"
    "                           convergence ladders of a scene: value, error, observed order, cost (CSV, figure)\n"
    "  compare --run DIR --hemocell OUTPUTDIR --walls Z0,Z1 --R R --shear-rate G | --csv FILE [-o DIR]\n"
    "                           an LBM result next to a bics run: differences (CSV, Markdown), figure\n"
    "  green --walls none|one|two --source x,y,z --target x,y,z [--wall X] [--gap W] [--regular] [--stress]\n"
    "        [--exact|--fast [--tol T]] [--periodic Ly,Lz]\n"
    "                           print the domain's Green's function (3x3)\n"
    "  version                  print the version\n"
    "  help                     this text\n"
    "\n"
    "bics COMMAND --help describes a command's options and outputs.\n";
}

// PETSc options that nothing used: a misspelling, or an option for a part this command did not run
// (-bics_ksp_monitor where nothing needed GMRES). Reported as an error once the command is done.
bool report_unused_petsc_options(bool root) {
  // options read only in PetscFinalize, still to come, count as used
  for (const char* n :
       {"-log_view", "-log_summary", "-log_all", "-log_trace", "-options_left", "-objects_dump", "-malloc_dump",
        "-malloc_view", "-memory_view", "-malloc_debug", "-log_view_memory", "-history", "-info", "-help"}) {
    PetscBool f = PETSC_FALSE;
    PetscOptionsHasName(nullptr, nullptr, n, &f);
  }
  PetscInt n = 0;
  char **names = nullptr, **values = nullptr;
  if (PetscOptionsLeftGet(nullptr, &n, &names, &values) != 0) return false;
  bool any = false;
  const auto& given = bics::app::petsc_options_given();
  for (PetscInt i = 0; i < n; ++i) {
    const std::string name = std::string("-").append(names[i]);
    if (std::find(given.begin(), given.end(), name) == given.end()) continue;  // bics's own
    any = true;
    if (root)
      std::fprintf(
          stderr,
          "bics: error: the PETSc option -%s was never used: misspelt, or for a solver this command did not need "
          "(the command itself completed)\n",
          names[i]);
  }
  PetscOptionsLeftRestore(nullptr, &n, &names, &values);
  return any;
}

// bics study and bics compare: the Python tools python/bics/study.py and compare.py, run in place
// of this process (before PETSc starts: each run a study makes is a bics run of its own). Returns
// only on failure.
int exec_python_tool(const std::string& tool, int argc, char** argv) {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) {
    std::fprintf(stderr, "bics %s: error: cannot find the bics binary itself (/proc/self/exe)\n", tool.c_str());
    return 1;
  }
  self[n] = '\0';
  std::string path = BICS_PYTHON_DIR;
  if (const char* old = std::getenv("PYTHONPATH"); old && *old) path += std::string(":") + old;
  setenv("PYTHONPATH", path.c_str(), 1);
  setenv("BICS", self, 1);
  const std::string module = "bics." + tool;
  std::vector<char*> args = {const_cast<char*>("python3"), const_cast<char*>("-m"), const_cast<char*>(module.c_str())};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv("/usr/bin/python3", args.data());
  std::fprintf(stderr,
               "bics %s: error: cannot run /usr/bin/python3 (install python3, python3-numpy, python3-h5py and "
               "python3-matplotlib: bash scripts/setup.sh)\n",
               tool.c_str());
  return 1;
}

int main(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "study" || std::string(argv[1]) == "compare"))
    return exec_python_tool(argv[1], argc, argv);
  bics::PetscEnvironment env(&argc, &argv, usage);
  if (env.status() != 0) return 1;
  // `bics ... | head` should end quietly, as any command-line tool does, not in PETSc's handler
  std::signal(SIGPIPE, SIG_DFL);
  const bool root = env.rank() == 0;
  bics::app::Args args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
      if (root) std::fputs(usage, args.empty() ? stderr : stdout);
      return args.empty() ? 2 : 0;
    }
    const std::string cmd = args[0];
    args.erase(args.begin());
    for (const auto& a : args)
      if (a == "--help") {
        const char* text = bics::app::command_help(cmd);
        if (!text) break;  // an unknown command is reported below
        if (root) std::fputs(text, stdout);
        return 0;
      }
    if (cmd == "version" || cmd == "--version") {
      if (root) std::printf("bics %s\n", bics::version);
      return 0;
    }
    int rc = -1;
    if (cmd == "accuracy") rc = bics::app::accuracy(args);
    if (cmd == "green") rc = bics::app::green(args);
    if (cmd == "check") rc = bics::app::check(args);
    if (cmd == "run") rc = bics::app::run(args);
    if (cmd == "pair") rc = bics::app::pair(args);
    if (cmd == "probe") rc = bics::app::probe(args);
    if (rc >= 0) return rc == 0 && report_unused_petsc_options(root) ? 1 : rc;
    if (root) std::fprintf(stderr, "bics: unknown command '%s'\n\n%s", cmd.c_str(), usage);
    return 2;
  } catch (const bics::Error& e) {
    if (root) std::fprintf(stderr, "bics: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    if (root) std::fprintf(stderr, "bics: internal error: %s\n", e.what());
    return 3;
  }
}
