#pragma once
// The one-line message of the core::InputError a call throws, for tests of bad input.
#include <string>

#include "core/types.hpp"

namespace strm::testing {

/// The message of the InputError `f` throws ("" if it throws none).
template <class F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace strm::testing
