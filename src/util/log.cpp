#include "bics/util/log.hpp"

#include <map>
#include <string>

#include "bics/util/error.hpp"

namespace bics::log {

namespace {
// Mirror of the events bics registered in PETSc's (process-wide) registry.
std::map<std::string, PetscLogEvent>& registry() {
  static std::map<std::string, PetscLogEvent> events;
  return events;
}
}  // namespace

PetscLogEvent event(const char* name) {
  static PetscClassId cls = 0;
  if (cls == 0 && PetscClassIdRegister("bics", &cls) != 0) throw Error("cannot register the PETSc log class");
  auto& events = registry();
  auto it = events.find(name);
  if (it != events.end()) return it->second;
  PetscLogEvent e = 0;
  if (PetscLogEventRegister(name, cls, &e) != 0) throw Error(std::string("cannot register the log event ") + name);
  events.emplace(name, e);
  return e;
}

int count(const char* name) {
  auto& events = registry();
  auto it = events.find(name);
  if (it == events.end()) return 0;
  PetscBool active = PETSC_FALSE;
  PetscLogIsActive(&active);
  if (!active) return 0;
  PetscEventPerfInfo info;
  if (PetscLogEventGetPerfInfo(0, it->second, &info) != 0) return 0;
  return info.count;
}

std::vector<std::pair<std::string, double>> times() {
  std::vector<std::pair<std::string, double>> out;
  PetscBool active = PETSC_FALSE;
  PetscLogIsActive(&active);
  if (!active) return out;
  for (const auto& [name, e] : registry()) {
    PetscEventPerfInfo info;
    if (PetscLogEventGetPerfInfo(0, e, &info) == 0) out.emplace_back(name, info.time);
  }
  return out;
}

}  // namespace bics::log
