#pragma once

#include <string>
#include <string_view>

namespace takt {

/// `text` as a TOML basic string, quotes included: `"`, `\` and control characters escaped, so that
/// any reader gets `text` back (what takt's file writers write a string as).
[[nodiscard]] std::string toml_string(std::string_view text);

}  // namespace takt
