#pragma once
// Collecting every problem of an input instead of stopping at the first: for loaders that report
// all of a file's bad keys together.

#include <string>
#include <vector>

#include "core/error.h"

namespace core {

/// A callable `collect(load)` that runs `load()` and appends the message of a core::Error it
/// throws to `problems` (other exceptions propagate). `problems` must outlive it.
inline auto ProblemCollector(std::vector<std::string>& problems) {
  return [&problems](auto&& load) {
    try {
      load();
    } catch (const Error& e) {
      problems.emplace_back(e.what());
    }
  };
}

}  // namespace core
