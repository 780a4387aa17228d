#pragma once

#include <toml++/toml.h>

#include <span>
#include <string>
#include <string_view>

#include "takt/io/toml_reader.hpp"
#include "takt/sweep/sweep_spec.hpp"

namespace takt {

/// Finds a sweep's dotted key in the base file (docs/sweep-spec.md, "Keys"): tables by name, arrays
/// of tables by an element's `name` or its index. InputError naming `field` when the base file lacks
/// the table or the base's format (`catalog`) does not define the key.
[[nodiscard]] BaseKey locate_base_key(std::string_view key, std::string_view base_text,
                                      const toml::table& base, const KeyCatalog& catalog,
                                      std::string_view field);

/// The base file's text with each key set to its value: a value in place, a key the file leaves at
/// its default on a new line under its table's header; comments and layout are kept.
[[nodiscard]] std::string case_text(std::string_view base_text, std::span<const BaseKey> keys,
                                    std::span<const SweepValue> values);

}  // namespace takt
