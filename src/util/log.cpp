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
std::map<std::string, PetscLogStage>& stages() {
  static std::map<std::string, PetscLogStage> s;
  return s;
}

// sum of a per-stage quantity over the main stage and the registered bics stages
template <class Get>
double over_stages(PetscLogEvent e, Get&& get) {
  double sum = 0.0;
  std::vector<int> ids = {0};
  for (const auto& [n, s] : stages()) ids.push_back(s);
  for (int s : ids) {
    PetscEventPerfInfo info;
    if (PetscLogEventGetPerfInfo(s, e, &info) == 0) sum += get(info);
  }
  return sum;
}
}  // namespace

PetscLogStage stage(const char* name) {
  auto& s = stages();
  auto it = s.find(name);
  if (it != s.end()) return it->second;
  PetscLogStage id = 0;
  if (PetscLogStageRegister(name, &id) != 0) throw Error(std::string("cannot register the log stage ") + name);
  s.emplace(name, id);
  return id;
}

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
  return int(over_stages(it->second, [](const PetscEventPerfInfo& i) { return double(i.count); }));
}

std::vector<std::pair<std::string, double>> times() {
  std::vector<std::pair<std::string, double>> out;
  PetscBool active = PETSC_FALSE;
  PetscLogIsActive(&active);
  if (!active) return out;
  for (const auto& [name, e] : registry())
    out.emplace_back(name, over_stages(e, [](const PetscEventPerfInfo& i) { return i.time; }));
  return out;
}

}  // namespace bics::log
