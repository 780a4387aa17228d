#pragma once

#include <toml++/toml.h>

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace takt {

/// Reads one TOML table with strict checking: each value must have the right type and be finite,
/// and every key that no reader asked for is an error. Messages name the full dotted key.
class TomlReader {
 public:
  /// `prefix` is the dotted path of this table ("" at the root, "accel." below it).
  TomlReader(const toml::table& table, std::string prefix);

  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] double number(std::string_view key);
  [[nodiscard]] std::optional<double> optional_number(std::string_view key);
  [[nodiscard]] long long integer(std::string_view key);
  [[nodiscard]] std::string string(std::string_view key);
  [[nodiscard]] std::vector<double> numbers(std::string_view key);
  /// A sub-table, or nullopt when absent.
  [[nodiscard]] std::optional<TomlReader> table(std::string_view key);

  /// Throws InputError for the first key no reader asked for; `context` says what was being read.
  void reject_unknown(std::string_view context) const;
  /// The full dotted name of a key of this table.
  [[nodiscard]] std::string field(std::string_view key) const { return prefix_ + std::string(key); }

 private:
  const toml::table* table_;
  std::string prefix_;
  std::set<std::string, std::less<>> used_;
};

}  // namespace takt
