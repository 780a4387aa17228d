#pragma once

#include <string_view>

namespace takt {

/// takt's version, "X.Y.Z" (the CMake project version): what `takt --version` prints and every
/// sidecar and summary records as `takt_version`.
[[nodiscard]] std::string_view version();

}  // namespace takt
