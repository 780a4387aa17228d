#pragma once

#include <charconv>
#include <stdexcept>
#include <string>

namespace takt {

/// Bad user input: the message names the field, the value and the rule it breaks.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// The shortest text that reads back as exactly `value` (for messages and files).
inline std::string format_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return {buffer, result.ptr};
}

}  // namespace takt
