#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <string_view>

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

/// Expects f() to throw an InputError whose message holds every piece.
template <class F>
void expect_input_error(F&& f, std::initializer_list<std::string_view> pieces) {
  const std::string message = input_error_of(f);
  ASSERT_FALSE(message.empty()) << "no InputError";
  for (const std::string_view piece : pieces) EXPECT_NE(message.find(piece), std::string::npos) << message;
}

}  // namespace takt::test
