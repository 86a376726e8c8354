#pragma once
// The project's one error type. Messages name what failed, the value, what is accepted and
// where to fix it; the kind decides the exit status of the holowalk executable.

#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace core {

enum class ErrorKind {
  kUsage,           ///< bad command line or input file: exit status 2
  kRuntime,         ///< the run itself failed: exit status 1
  kPhysics,         ///< the simulation blew up (NaN, explosion): deterministic for its seed
  kInfrastructure,  ///< a worker crashed, hung or was killed: retried by the pool
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

/// Usage or input error: `UsageError("--jobs {} is not a positive integer", value)`.
template <typename... Args>
Error UsageError(fmt::format_string<Args...> format, Args&&... args) {
  return Error(ErrorKind::kUsage, fmt::format(format, std::forward<Args>(args)...));
}

/// Runtime failure that is nobody's input mistake.
template <typename... Args>
Error RuntimeError(fmt::format_string<Args...> format, Args&&... args) {
  return Error(ErrorKind::kRuntime, fmt::format(format, std::forward<Args>(args)...));
}

/// Exit status for an error kind: 2 for usage, 3 for a physics failure (final for its seed: a
/// worker pool records it instead of retrying), 1 otherwise.
inline int ExitStatus(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kUsage: return 2;
    case ErrorKind::kPhysics: return 3;
    default: return 1;
  }
}

[[noreturn]] void CheckFailed(const char* file, int line, const char* condition,
                              const std::string& detail);

}  // namespace core

/// Always-on check for programming errors; reports file, line, the condition and values.
#define HOLOWALK_CHECK(cond, ...)                                              \
  do {                                                                         \
    if (!(cond)) ::core::CheckFailed(__FILE__, __LINE__, #cond, fmt::format("" __VA_ARGS__)); \
  } while (false)
