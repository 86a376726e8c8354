#pragma once
// The message of the usage error (core::ErrorKind::kUsage) that `f` throws; the test fails when
// `f` throws nothing or another kind of error.

#include <catch2/catch.hpp>
#include <functional>
#include <string>

#include "core/error.h"

namespace test_support {

inline std::string UsageErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::Error& e) {
    CHECK(e.kind() == core::ErrorKind::kUsage);
    return e.what();
  }
  FAIL("no error");
  return {};
}

}  // namespace test_support
