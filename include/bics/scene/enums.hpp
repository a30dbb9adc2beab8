#pragma once
// The scene's enumerations, each with the names a scene file spells it by. A scene's strings are
// parsed into these once (scene.cpp); everything after compares enumerators, and prints a value
// by its name (name(), operator<<), so that messages, summary.json and checkpoints keep the
// scene file's spelling.
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace bics::scene {

enum class Walls { none, one, two };
enum class Lateral { unbounded, periodic };
enum class Model { capsule, rbc, drop, rigid };
enum class Law { skalak, neo_hookean };
enum class Integrator { heun, rk4, adaptive, semi_implicit, ros2 };
/// Two walls: the tabulated Liron-Mochon kernel, or its quadrature (slow, a reference).
enum class KernelEvaluation { fast, exact };
/// A periodic box between two walls: the kernel's smooth part from its table, or spectrally.
enum class WallSmooth { table, spectral };
/// The units of the scene's own values.
enum class UnitSystem { dimensionless, physical };
/// The units of diagnostics.csv and run.h5.
enum class OutputUnits { reduced, physical };

/// Names<E>::list: every enumerator of E with its name.
template <class E>
struct Names;

#define BICS_SCENE_NAMES(E, ...)                                                     \
  template <>                                                                        \
  struct Names<E> {                                                                  \
    static inline const std::vector<std::pair<E, const char*>> list = {__VA_ARGS__}; \
  };
BICS_SCENE_NAMES(Walls, {Walls::none, "none"}, {Walls::one, "one"}, {Walls::two, "two"})
BICS_SCENE_NAMES(Lateral, {Lateral::unbounded, "unbounded"}, {Lateral::periodic, "periodic"})
BICS_SCENE_NAMES(Model, {Model::capsule, "capsule"}, {Model::rbc, "rbc"}, {Model::drop, "drop"},
                 {Model::rigid, "rigid"})
BICS_SCENE_NAMES(Law, {Law::skalak, "skalak"}, {Law::neo_hookean, "neo-hookean"})
BICS_SCENE_NAMES(Integrator, {Integrator::heun, "heun"}, {Integrator::rk4, "rk4"}, {Integrator::adaptive, "adaptive"},
                 {Integrator::semi_implicit, "semi-implicit"}, {Integrator::ros2, "ros2"})
BICS_SCENE_NAMES(KernelEvaluation, {KernelEvaluation::fast, "fast"}, {KernelEvaluation::exact, "exact"})
BICS_SCENE_NAMES(WallSmooth, {WallSmooth::table, "table"}, {WallSmooth::spectral, "spectral"})
BICS_SCENE_NAMES(UnitSystem, {UnitSystem::dimensionless, "dimensionless"}, {UnitSystem::physical, "physical"})
BICS_SCENE_NAMES(OutputUnits, {OutputUnits::reduced, "reduced"}, {OutputUnits::physical, "physical"})
#undef BICS_SCENE_NAMES

/// The name of e, as a scene file spells it.
template <class E, class = decltype(Names<E>::list)>
std::string name(E e) {
  for (const auto& [v, n] : Names<E>::list)
    if (v == e) return n;
  return "(invalid " + std::to_string(int(e)) + ")";
}

/// The enumerator a scene file's name stands for, if any.
template <class E>
std::optional<E> from_name(const std::string& s) {
  for (const auto& [v, n] : Names<E>::list)
    if (s == n) return v;
  return std::nullopt;
}

/// Every name of E, in the enumeration's order.
template <class E>
std::vector<std::string> names() {
  std::vector<std::string> out;
  for (const auto& vn : Names<E>::list) out.push_back(vn.second);
  return out;
}

template <class E, class = decltype(Names<E>::list)>
std::ostream& operator<<(std::ostream& o, E e) {
  return o << name(e);
}

}  // namespace bics::scene
