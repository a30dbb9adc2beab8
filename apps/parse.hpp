#pragma once
// Command-line values: a number, a point x,y,z. Each bad value is a bics::Error naming the option.
#include <Eigen/Core>
#include <sstream>
#include <string>
#include <vector>

#include "bics/util/error.hpp"

namespace bics::app {

inline Eigen::Vector3d parse_point(const std::string& key, const std::string& v) {
  std::stringstream ss(v);
  Eigen::Vector3d p;
  char c1 = 0, c2 = 0;
  if (!(ss >> p[0] >> c1 >> p[1] >> c2 >> p[2]) || c1 != ',' || c2 != ',' || !ss.eof())
    throw Error(key + " takes three comma-separated numbers such as 0.5,0,1.2 (got '" + v + "')");
  return p;
}

inline double parse_number(const std::string& key, const std::string& v) {
  try {
    std::size_t n = 0;
    const double d = std::stod(v, &n);
    if (n == v.size()) return d;
  } catch (const std::exception&) {
  }
  throw Error(key + " takes a number (got '" + v + "')");
}

/// The PETSc option families bics passes on (single dash, after a command's own options).
inline const std::vector<std::string>& petsc_option_families() {
  static const std::vector<std::string> f = {"-log_",
                                             "-help",
                                             "-bics_",
                                             "-ksp_",
                                             "-pc_",
                                             "-options_",
                                             "-malloc",
                                             "-info",
                                             "-on_error_",
                                             "-fp_trap",
                                             "-no_signal_handler",
                                             "-memory_view",
                                             "-objects_dump",
                                             "-history",
                                             "-start_in_debugger",
                                             "-debugger",
                                             "-mpi_"};
  return f;
}

/// The PETSc options found on the command line by petsc_option (so that those nothing used can be
/// told from the command's own options, which PETSc's database holds too).
inline std::vector<std::string>& petsc_options_given() {
  static std::vector<std::string> given;
  return given;
}

/// args[i] begins with a single dash and is not one of the command's own options: a PETSc option,
/// if it belongs to a family bics passes to PETSc (else a mistake, such as -O for -o, which PETSc
/// would take silently, with the next argument as its value). Returns the number of arguments it
/// takes: 2 when the next argument is its value (PETSc's rule: it does not begin with '-'), else 1.
inline std::size_t petsc_option(const std::vector<std::string>& args, std::size_t i, const std::string& command) {
  const std::string& a = args[i];
  bool known = false;
  for (const auto& f : petsc_option_families()) known = known || a.rfind(f, 0) == 0;
  if (!known)
    throw Error(command + ": unknown option '" + a + "'; its own options are listed by `" + command +
                " --help`, and PETSc's (single dash) must begin with -log_, -bics_ksp_, -ksp_, -pc_, -options_, "
                "-malloc, -info or -help");
  petsc_options_given().push_back(a);
  return i + 1 < args.size() && !args[i + 1].empty() && args[i + 1][0] != '-' ? 2 : 1;
}

}  // namespace bics::app
