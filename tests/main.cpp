// Test entry point: sets the rapidcheck case count from TAKT_RANDOM_CASES before any property runs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "support/random_cases.hpp"

int main(int argc, char** argv) {
  if (std::getenv("RC_PARAMS") == nullptr) {
    const std::string params = "max_success=" + std::to_string(takt::test::random_cases()) + " seed=20230509";
    setenv("RC_PARAMS", params.c_str(), 0);
  }
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
