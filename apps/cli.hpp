#pragma once
// A command's command line, by CLI11: each option declared once, with its help, value name, range
// and default, and `bics COMMAND --help` generated from the declarations. PETSc options (a single
// dash and more than one letter, such as -log_view) are set aside before parsing: they belong to
// PETSc, which read them at start-up (parse.hpp's petsc_option says which families pass).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "commands.hpp"

namespace bics::app {

class CommandLine {
 public:
  /// command: its words after "bics" ("run", "accuracy surface"); summary: what it does, one
  /// paragraph; details: what follows the options in --help (outputs, notes), paragraphs of text
  CommandLine(const std::string& command, const std::string& summary, const std::string& details = "");
  CLI::App* operator->() { return &app_; }
  CLI::App& app() { return app_; }
  /// Parses args (those after the command's words). Returns false when --help was asked: the help
  /// is then printed on rank 0 and the command returns 0. A bad argument throws a bics::Error that
  /// names it and points to --help.
  bool parse(const Args& args);
  /// whether the option (by any of its names, e.g. "--ca") was given
  bool given(const std::string& name) const;
  std::string help() const { return app_.help(); }

 private:
  std::string command_;
  CLI::App app_;
};

/// Validators whose messages say what is wanted: a whole number or a number in [lo, hi] (open at
/// an end where *_open), a comma-separated point x,y,z, a list of numbers
CLI::Validator whole_in(long lo, long hi);
CLI::Validator number_in(double lo, double hi, bool lo_open = false, bool hi_open = false);
CLI::Validator one_of(const std::vector<std::string>& names);
CLI::Validator point3();

/// The one-line summaries of every command, in the order `bics help` lists them
struct CommandSummary {
  const char* name;
  const char* synopsis;  // its arguments, e.g. "SCENE [options]"
  const char* summary;
};
const std::vector<CommandSummary>& command_summaries();

}  // namespace bics::app
