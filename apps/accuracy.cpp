// bics accuracy STUDY [--csv]: error-versus-cost tables, one study per physical module.
#include <cstdio>

#include "bics/util/error.hpp"
#include "commands.hpp"

namespace bics::app {

int accuracy(const Args& args) {
  require(!args.empty(),
          "bics accuracy needs a study name: bics accuracy "
          "surface|membrane|quadrature|capsule|green|drag|wall-grid|wall-spectral [--csv]");
  const std::string& study = args[0];
  const Args rest(args.begin() + 1, args.end());
  if (study == "surface") return accuracy_surface(rest);
  if (study == "membrane") return accuracy_membrane(rest);
  if (study == "quadrature") return accuracy_quadrature(rest);
  if (study == "capsule") return accuracy_capsule(rest);
  if (study == "green") return accuracy_green(rest);
  if (study == "drag") return accuracy_drag(rest);
  if (study == "wall-grid") return accuracy_wall_grid(rest);
  if (study == "wall-spectral") return accuracy_wall_spectral(rest);
  throw Error("unknown accuracy study '" + study +
              "'; available: surface, membrane, quadrature, capsule, green, drag, wall-grid, wall-spectral");
}

}  // namespace bics::app
