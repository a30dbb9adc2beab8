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

/// How many times the event ran on this rank in the main stage (0 when logging is off).
int count(const char* name);

/// Wall time (s) spent in each bics event on this rank, by name (empty when logging is off).
std::vector<std::pair<std::string, double>> times();

}  // namespace bics::log
