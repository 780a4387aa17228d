#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "takt/choice.hpp"
#include "takt/error.hpp"

namespace takt {

/// Parses TOML text; a syntax error becomes an InputError "SOURCE:LINE:COLUMN: TOML syntax error: …".
[[nodiscard]] toml::table parse_toml(std::string_view text, std::string_view source);

/// The whole content of a file; an InputError naming it when it cannot be read.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& path);

/// The value a reader asks a key for (what a sweep may set it to, docs/sweep-spec.md).
/// kPath: a string naming a file, relative to the file it is read from.
enum class KeyType { kNumber, kInteger, kString, kPath, kOther };

/// What the readers asked of one file: each table's allowed keys (by the table's dotted prefix, "" at
/// the root, "station[1]." below it) and the type each scalar key was asked as, present or not.
struct KeyCatalog {
  std::map<std::string, std::vector<std::string>, std::less<>> tables;
  std::map<std::string, KeyType, std::less<>> types;
};

/// While it lives, every TomlReader on this thread writes what it is asked into `catalog`.
class KeyCatalogScope {
 public:
  explicit KeyCatalogScope(KeyCatalog& catalog);
  ~KeyCatalogScope();
  KeyCatalogScope(const KeyCatalogScope&) = delete;
  KeyCatalogScope& operator=(const KeyCatalogScope&) = delete;

 private:
  KeyCatalog* previous_;
};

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
  /// An integer in [lo, hi], or `fallback` when the key is absent; InputError naming the range otherwise.
  [[nodiscard]] int integer_in(std::string_view key, long long lo, long long hi, long long fallback);
  [[nodiscard]] std::string string(std::string_view key);
  /// A string naming another file, relative to this file's folder (a sweep's cases rewrite it).
  [[nodiscard]] std::string path(std::string_view key);
  [[nodiscard]] std::vector<double> numbers(std::string_view key);
  [[nodiscard]] std::vector<std::string> strings(std::string_view key);
  /// Is the key's value an array (of any elements)?
  [[nodiscard]] bool holds_array(std::string_view key) const;
  /// An array of arrays of finite numbers ([[250.0, 19.0], [660.0, 12.1]]); rows may differ in length.
  [[nodiscard]] std::vector<std::vector<double>> number_rows(std::string_view key);
  /// One of the words `choices` allows, as its value; InputError naming the key and the words otherwise.
  template <class E, std::size_t N>
  [[nodiscard]] E choice(std::string_view key, const Choices<E, N>& choices) {
    return choose(choices, string(key), field(key));
  }
  /// The key's value as it is (for a reader that takes values of several types), nullptr when absent.
  [[nodiscard]] const toml::node* node(std::string_view key);
  /// An array of tables ([[key]]); throws InputError unless every element is a table.
  [[nodiscard]] std::vector<TomlReader> tables(std::string_view key);
  /// A sub-table, or nullopt when absent.
  [[nodiscard]] std::optional<TomlReader> table(std::string_view key);

  /// Throws InputError "unknown key 'FIELD' CONTEXT (allowed: A, B, …)" for the first key no reader
  /// asked for; `context` says what was being read ("" for nothing). `allowed` is the table's keys,
  /// the one list of them: a reader that read a key outside it has a bug (std::logic_error).
  void reject_unknown(std::string_view context, std::initializer_list<std::string_view> allowed) const;
  /// The same with a list built at run time.
  void reject_unknown(std::string_view context, std::span<const std::string_view> allowed) const;
  /// The full dotted name of a key of this table.
  [[nodiscard]] std::string field(std::string_view key) const { return prefix_ + std::string(key); }

 private:
  /// Marks the key read and notes its type in the thread's catalog, if one is open.
  void note(std::string_view key, KeyType type);

  const toml::table* table_;
  std::string prefix_;
  std::set<std::string, std::less<>> used_;
};

/// The `kind` string at the root of TOML text, or nullopt when it has none or does not parse (its
/// reader reports that).
[[nodiscard]] std::optional<std::string> toml_kind(std::string_view toml_text);

/// Runs read(reader of the root table) on parsed TOML, prefixing any InputError with `source`.
template <class Read>
auto read_toml(std::string_view text, std::string_view source, Read read) {
  const toml::table table = parse_toml(text, source);
  try {
    TomlReader root(table, "");
    return read(root);
  } catch (const InputError& e) {
    throw InputError(std::string(source) + ": " + e.what());
  }
}

}  // namespace takt
