// Names for typed tests over the core's scalar types: Fixed, float, double.
#pragma once

#include <string>

#include "shizuku/real.h"

namespace shizuku {

/// The third argument of TYPED_TEST_SUITE, so that test names read ".../fixed" and so that
/// clang's -Wpedantic accepts the macro (it needs at least one variadic argument).
struct RealNames {
  template <class T>
  static std::string GetName(int) {
    return RealName<T>();
  }
};

}  // namespace shizuku
