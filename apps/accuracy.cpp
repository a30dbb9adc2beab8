// bics accuracy STUDY [--csv]: error-versus-cost tables, one study per physical module.
#include <cstdio>

#include "bics/util/error.hpp"
#include "cli.hpp"

namespace bics::app {

namespace {
struct Study {
  const char* name;
  int (*run)(const Args&);
};
const Study studies[] = {{"surface", accuracy_surface},       {"membrane", accuracy_membrane},
                         {"quadrature", accuracy_quadrature}, {"capsule", accuracy_capsule},
                         {"green", accuracy_green},           {"drag", accuracy_drag},
                         {"wall-grid", accuracy_wall_grid},   {"wall-spectral", accuracy_wall_spectral}};
}  // namespace

int accuracy(const Args& args) {
  std::vector<std::string> names;
  for (const Study& s : studies) names.emplace_back(s.name);
  if (!args.empty() && args[0][0] != '-') {
    for (const Study& s : studies)
      if (args[0] == s.name) return s.run(Args(args.begin() + 1, args.end()));
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw Error("unknown accuracy study '" + args[0] + "'; the studies: " + list);
  }
  // no study named: --help, or the message that one is needed
  std::string study;
  CommandLine cl("accuracy",
                 "Error-versus-cost tables against exact values or a fine reference, with seconds per evaluation, "
                 "so that the cost of each digit is visible: one study per module. `bics accuracy STUDY --help` "
                 "says what a study measures and lists its options.",
                 "Every study prints the columns case,quantity,param,value,error,seconds, with --csv as CSV.");
  cl->add_option("STUDY", study, "the study")->type_name("")->required()->check(one_of(names));
  cl.parse(args);
  return 0;
}

}  // namespace bics::app
