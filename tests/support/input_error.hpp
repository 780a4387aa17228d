#pragma once

#include <string>

#include "takt/error.hpp"

namespace takt::test {

/// The message of the InputError that f() throws, or "" when it throws none.
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace takt::test
