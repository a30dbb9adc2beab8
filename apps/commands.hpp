#pragma once
// Subcommands of the bics command line: each takes the arguments after its name and returns
// the process exit status. PETSc (and MPI) is initialized before any of them runs.
#include <string>
#include <vector>

namespace bics::app {

using Args = std::vector<std::string>;

int accuracy(const Args& args);
int accuracy_surface(const Args& args);
int accuracy_membrane(const Args& args);
int accuracy_quadrature(const Args& args);
int accuracy_capsule(const Args& args);
int accuracy_green(const Args& args);
int accuracy_drag(const Args& args);
int accuracy_wall_grid(const Args& args);
int accuracy_wall_spectral(const Args& args);
int green(const Args& args);
int check(const Args& args);
int run(const Args& args);
int pair(const Args& args);
int probe(const Args& args);

}  // namespace bics::app
