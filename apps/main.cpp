// bics: boundary-integral Stokes flow of deformable cells between two walls.
//
//   bics help                    the commands (cli.cpp's command_summaries)
//   bics COMMAND --help          a command's options, generated from their declarations (cli.hpp)
//
// Every command accepts PETSc options (-log_view, -help, ...) after its own arguments; bics study and
// bics compare are the Python tools python/bics/study.py and compare.py.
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
#include "cli.hpp"
#include "parse.hpp"

namespace {
// bics help: every command with its arguments and what it does (cli.cpp's command_summaries)
std::string usage() {
  std::string u = "usage: bics COMMAND [ARGS] [PETSc options]\n\ncommands:\n";
  for (const auto& c : bics::app::command_summaries()) {
    std::string head = std::string("  ") + c.name + " " + c.synopsis;
    if (head.size() > 40)
      head += "\n" + std::string(42, ' ');
    else
      head.resize(42, ' ');
    u += head + c.summary + "\n";
  }
  return u +
         "\n`bics COMMAND --help` lists a command's options with their defaults and what it writes. PETSc options\n"
         "(-log_view, -help, -bics_ksp_monitor) follow a command's own.\n";
}
}  // namespace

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
  const std::string text = usage();
  bics::PetscEnvironment env(&argc, &argv, text.c_str());
  if (env.status() != 0) return 1;
  // `bics ... | head` should end quietly, as any command-line tool does, not in PETSc's handler
  std::signal(SIGPIPE, SIG_DFL);
  const bool root = env.rank() == 0;
  bics::app::Args args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
      if (root) std::fputs(text.c_str(), args.empty() ? stderr : stdout);
      return args.empty() ? 2 : 0;
    }
    const std::string cmd = args[0];
    args.erase(args.begin());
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
    if (root) std::fprintf(stderr, "bics: unknown command '%s'\n\n%s", cmd.c_str(), text.c_str());
    return 2;
  } catch (const bics::Error& e) {
    if (root) std::fprintf(stderr, "bics: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    if (root) std::fprintf(stderr, "bics: internal error: %s\n", e.what());
    return 3;
  }
}
