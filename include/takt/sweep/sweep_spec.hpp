#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "takt/io/toml_reader.hpp"

namespace takt {

/// One value a varied key or a command option takes: a whole number, a number, a word, a flag.
using SweepValue = std::variant<long long, double, std::string, bool>;

/// The value as a TOML literal (600.0, 60, "foup", true): what a case file holds.
[[nodiscard]] std::string toml_literal(const SweepValue& value);
/// The value as a command-line word or a CSV cell (600, 60, foup, true).
[[nodiscard]] std::string value_text(const SweepValue& value);

/// Where a varied key sits in the base file: its dotted name as the sweep gives it, the reader's
/// name of it ("station[1].theta"), the type the base's reader asks of it, and where its value is in
/// the base file's text (or where the line that sets it goes, for a key the file leaves at its default).
struct BaseKey {
  std::string key;              ///< as written in [[vary]]: station.aligner.theta
  std::string field;            ///< as the reader names it: station[1].theta
  std::optional<KeyType> type;  ///< none when the reader did not ask for it (any scalar then)
  std::size_t begin = 0;  ///< byte offsets of the value in the base text; begin == end: a new line there
  std::size_t end = 0;
  std::string name;  ///< the key's last part (what a new line sets)
};

/// One [[vary]] table: a key and the values it takes (given, or a range's grid points); under
/// latin-hypercube sampling a range only.
struct SweepAxis {
  BaseKey key;
  std::vector<SweepValue> values;  ///< given values, or the grid points of `range`
  std::optional<std::pair<double, double>> range;
};

/// How cases are drawn from the axes (docs/sweep-spec.md, "Sampling").
enum class SamplingKind { kGrid, kLatinHypercube };
inline constexpr Choices<SamplingKind, 2> kSamplingKinds{
    {{"grid", SamplingKind::kGrid}, {"latin-hypercube", SamplingKind::kLatinHypercube}}};

struct Sampling {
  SamplingKind kind = SamplingKind::kGrid;
  int count = 0;  ///< latin-hypercube cases
  std::uint64_t seed = 1;
};

/// One command option of every case: `--NAME VALUE`, or `--NAME` alone for true.
struct SweepArg {
  std::string name;
  SweepValue value;
};

/// A sweep file, checked against its base file (docs/sweep-spec.md).
struct SweepSpec {
  std::filesystem::path folder;  ///< the sweep file's folder: relative paths start there
  std::filesystem::path base;    ///< as written, relative to `folder`
  std::string base_text;         ///< the base file's content, each case's starting point
  std::string command;
  std::vector<SweepArg> args;
  std::string plot;               ///< the figure plotted (the command's headline figure unless set)
  std::optional<double> timeout;  ///< [s] a case's longest run
  std::vector<SweepAxis> vary;
  Sampling sampling;
  /// The base's other keys that name files (a design spec's robot), with their values as the base
  /// gives them: each case's file names the same files from its own folder.
  std::vector<std::pair<BaseKey, std::string>> file_keys;
};

/// Throws InputError "SOURCE: FIELD …" naming the key at fault: an unknown key of the sweep file, a
/// base file that cannot be read, a varied key the base's format does not define or a value of
/// another type, an empty range, a count below 1, an unknown command, --out among the args.
[[nodiscard]] SweepSpec parse_sweep_spec(std::string_view toml_text, const std::filesystem::path& source);
[[nodiscard]] SweepSpec load_sweep_spec(const std::filesystem::path& path);

}  // namespace takt
