#include "bics/util/error.hpp"

namespace bics {

Error::Error(const std::string& message) : std::runtime_error(message) {}

void require(bool cond, const std::string& message) {
  if (!cond) throw Error(message);
}

}  // namespace bics
