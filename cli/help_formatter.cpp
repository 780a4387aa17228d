#include "help_formatter.hpp"

#include <algorithm>
#include <sstream>

namespace takt::cli {
namespace {

// Columns of the help text: an 80-column terminal, one left free.
constexpr std::size_t kHelpWidth = 79;
// The subcommand list: the name, padded to this column, then its summary.
constexpr std::size_t kSummaryColumn = 14;
constexpr std::size_t kListIndent = 2;

}  // namespace

std::string summary_of(const std::string& description) {
  std::size_t end = description.size();
  for (const char* boundary : {". ", ": ", " ("}) end = std::min(end, description.find(boundary));
  std::string first = description.substr(0, end);
  if (!first.empty() && first.back() == '.') first.pop_back();
  return first;
}

std::string wrapped(const std::string& text, std::size_t width) {
  std::istringstream words(text);
  std::string word, line, out;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + '\n';
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

std::string HelpFormatter::make_subcommand(const CLI::App* sub) const {
  std::string name = std::string(kListIndent, ' ') + sub->get_display_name(true);
  name += name.size() < kSummaryColumn ? std::string(kSummaryColumn - name.size(), ' ') : std::string("  ");
  return name + summary_of(sub->get_description()) + '\n';
}

std::string HelpFormatter::make_description(const CLI::App* app) const {
  const std::string description = app->get_description();
  return description.empty() ? std::string() : wrapped(description, kHelpWidth) + "\n\n";
}

}  // namespace takt::cli
