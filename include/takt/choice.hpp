#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "takt/error.hpp"

namespace takt {

/// One allowed word of a file key and the value it stands for.
template <class E>
struct Choice {
  std::string_view name;
  E value;
};

/// The words a key allows, in the order messages list them: defined once beside their enum, they
/// give the reader its values, the messages their "(allowed …)" text and the writers the names.
template <class E, std::size_t N>
using Choices = std::array<Choice<E>, N>;

/// The word for `value` (the first listed, where several words mean the same).
template <class E, std::size_t N>
[[nodiscard]] constexpr std::string_view name_of(const Choices<E, N>& choices, E value) {
  for (const auto& c : choices) {
    if (c.value == value) return c.name;
  }
  return {};
}

/// The value a word stands for, or nullopt when it is not allowed.
template <class E, std::size_t N>
[[nodiscard]] constexpr std::optional<E> value_of(const Choices<E, N>& choices, std::string_view name) {
  for (const auto& c : choices) {
    if (c.name == name) return c.value;
  }
  return std::nullopt;
}

/// The allowed words as a message says them: "\"a\" or \"b\"", "\"a\", \"b\" or \"c\"", and from
/// four words on "one of a, b, c, d".
template <class E, std::size_t N>
[[nodiscard]] std::string allowed_names(const Choices<E, N>& choices) {
  constexpr std::size_t kQuotedUpTo = 3;
  std::string out = N > kQuotedUpTo ? "one of " : "";
  for (std::size_t i = 0; i < N; ++i) {
    const std::string name(choices[i].name);
    if (N > kQuotedUpTo) {
      out += (i ? ", " : "") + name;
    } else {
      out += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + ("\"" + name + "\"");
    }
  }
  return out;
}

/// The value of `name` for the key `field`; InputError "FIELD must be … (got "NAME")" otherwise.
template <class E, std::size_t N>
[[nodiscard]] E choose(const Choices<E, N>& choices, std::string_view name, std::string_view field) {
  if (const auto value = value_of(choices, name)) return *value;
  throw InputError(std::string(field) + " must be " + allowed_names(choices) + " (got \"" +
                   std::string(name) + "\")");
}

}  // namespace takt
