#pragma once
// Errors that reach the user: one message that names the problem and the fix.
#include <stdexcept>
#include <string>

namespace bics {

/// Thrown for bad input or an impossible request. what() is a complete sentence that
/// a user can act on; the command line prints it and exits non-zero.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message);
};

/// Throws bics::Error(message) unless cond holds.
void require(bool cond, const std::string& message);

}  // namespace bics
