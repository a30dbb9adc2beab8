#pragma once
// PETSc log events for bics' own work, so -log_view shows where the time goes.
#include <petsclog.h>

#include <string>
#include <utility>
#include <vector>

namespace bics::log {

/// The PETSc event of this name, registered on first use under the class "bics".
PetscLogEvent event(const char* name);

/// Times one scope as the event.
class Scope {
 public:
  explicit Scope(PetscLogEvent e) : e_(e) { PetscLogEventBegin(e_, 0, 0, 0, 0); }
  ~Scope() { PetscLogEventEnd(e_, 0, 0, 0, 0); }
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  PetscLogEvent e_;
};

/// The PETSc log stage of this name, registered on first use; -log_view reports each stage apart.
PetscLogStage stage(const char* name);

/// Runs one scope in the stage.
class StageScope {
 public:
  explicit StageScope(PetscLogStage s) { PetscLogStagePush(s); }
  ~StageScope() { PetscLogStagePop(); }
  StageScope(const StageScope&) = delete;
  StageScope& operator=(const StageScope&) = delete;
};

/// How many times the event ran on this rank, over the main stage and the bics stages (0 when
/// logging is off).
int count(const char* name);

/// Wall time (s) spent in each bics event on this rank over all stages, by name (empty when logging is off).
std::vector<std::pair<std::string, double>> times();

}  // namespace bics::log
