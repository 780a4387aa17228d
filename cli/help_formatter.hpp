#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

namespace takt::cli {

/// `takt --help` lists each subcommand with its summary, the first clause of its description, on
/// one line; `takt COMMAND --help` gives the whole description wrapped to the terminal's width.
class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_subcommand(const CLI::App* sub) const override;
  std::string make_description(const CLI::App* app) const override;
};

/// A description's first clause: up to its first full stop, colon or parenthesis.
[[nodiscard]] std::string summary_of(const std::string& description);

/// `text` broken at spaces into lines of at most `width` characters (a longer word stands alone).
[[nodiscard]] std::string wrapped(const std::string& text, std::size_t width);

}  // namespace takt::cli
