#include "core/error.h"

namespace core {

void CheckFailed(const char* file, int line, const char* condition, const std::string& detail) {
  throw std::logic_error(fmt::format("internal check failed at {}:{}: {}{}{}", file, line,
                                     condition, detail.empty() ? "" : ": ", detail));
}

}  // namespace core
