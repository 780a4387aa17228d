#pragma once

#include <span>
#include <string>
#include <string_view>

#include "takt/io/toml_reader.hpp"

namespace takt {

/// A takt command a sweep can run on each case's file (docs/sweep-spec.md, "Commands").
struct SweepCommand {
  std::string_view name;
  /// The file of its outputs that holds its figures; for a command that prints them instead
  /// (`prints`), the file its standard output is kept in.
  std::string_view summary;
  std::string_view headline;  ///< the figure a sweep plots unless `plot` says otherwise
  bool prints = false;        ///< figures on standard output, no --out
  bool threads = false;       ///< takes --threads (each case then runs on 1 unless the args say otherwise)
  /// Reads the command's file as the command does (InputError "SOURCE: FIELD …" when it refuses it).
  void (*read)(std::string_view text, std::string_view source) = nullptr;
};

/// Every command a sweep can run.
[[nodiscard]] std::span<const SweepCommand> sweep_commands();
/// The command of that name; InputError naming `field` and the names otherwise.
[[nodiscard]] const SweepCommand& sweep_command(std::string_view name, std::string_view field);

/// What the command's reader asks of this file: each table's keys and their types (the base's format).
[[nodiscard]] KeyCatalog base_catalog(const SweepCommand& command, std::string_view text,
                                      std::string_view source);

}  // namespace takt
