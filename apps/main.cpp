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

#include <csignal>
#include <cstdio>
#include <exception>
#include <string>

#include "bics/util/error.hpp"
#include "bics/util/petsc_env.hpp"
#include "bics/version.hpp"
#include "commands.hpp"

namespace {
const char* usage =
    "usage: bics COMMAND [ARGS] [PETSc options]\n"
    "\n"
    "commands:\n"
    "  run SCENE [-o DIR] [--overwrite|--resume] [--max-steps N]\n"
    "                           run a scene: diagnostics.csv, summary.json, checkpoints\n"
    "  check SCENE              validate a scene, print its parameters and active effects\n"
    "  pair [-o DIR] [--model capsule|rbc|rigid] [--gaps W1,...] [--box Ly,Lz] [--t-max T]\n"
    "                           pair interaction between two walls until dZ is stationary\n"
    "  probe SCENE [--state FILE] --at x,y,z | --line x,y,z:x,y,z:N [--radius R] [-o FILE]\n"
    "                           the flow of the scene's cells at points (CSV)\n"
    "  probe SCENE [--state FILE] --cell-velocities [--cells I,J,...|none]\n"
    "                           each cell's velocity, from some cells' loads only (CSV)\n"
    "  accuracy STUDY [--csv]   error-versus-cost tables; STUDY: surface, membrane,\n"
    "                           quadrature, capsule, green, drag, wall-grid\n"
    "  green --walls none|one|two --source x,y,z --target x,y,z [--wall X] [--gap W] [--regular] [--stress]\n"
    "        [--exact|--fast [--tol T]] [--periodic Ly,Lz]\n"
    "                           print the domain's Green's function (3x3)\n"
    "  version                  print the version\n"
    "  help                     this text\n"
    "\n"
    "bics COMMAND --help describes a command's options and outputs.\n";
}

int main(int argc, char** argv) {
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
    if (cmd == "accuracy") return bics::app::accuracy(args);
    if (cmd == "green") return bics::app::green(args);
    if (cmd == "check") return bics::app::check(args);
    if (cmd == "run") return bics::app::run(args);
    if (cmd == "pair") return bics::app::pair(args);
    if (cmd == "probe") return bics::app::probe(args);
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
