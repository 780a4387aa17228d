#include "takt/sweep/sweep_command.hpp"

#include <array>

#include "takt/error.hpp"
#include "takt/spec/cell_file.hpp"
#include "takt/spec/design_file.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/path_file.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt {
namespace {

void read_cell(std::string_view text, std::string_view source) {
  (void)parse_cell_spec(text, source);
}

void read_design(std::string_view text, std::string_view source) {
  (void)parse_design_input(text, source);
}

// A profile spec, a move or a path file, told apart as `takt evaluate` does.
void read_motion(std::string_view text, std::string_view source) {
  if (is_blade_path_text(text)) {
    (void)parse_blade_path_spec(text, source);
  } else if (is_move_text(text)) {
    (void)parse_move_spec(text, source);
  } else if (is_path_text(text)) {
    (void)parse_path_spec(text, source);
  } else {
    (void)parse_specified_profile(text, source);
  }
}

// The summaries' file names and headline figures are those the commands write (their --help texts).
constexpr std::array kCommands{
    SweepCommand{"cycle", "cycle.json", "wafers_per_hour", false, true, read_cell},
    SweepCommand{"transfer", "summary.json", "transfer_time", false, true, read_cell},
    SweepCommand{"lot", "lot.json", "makespan", false, true, read_cell},
    SweepCommand{"swap", "summary.json", "swap_time", false, true, read_cell},
    SweepCommand{"design", "summary.json", "knee.travel_time", false, false, read_design},
    SweepCommand{"evaluate", "evaluate.json", "travel_time", true, false, read_motion},
    SweepCommand{"simulate", "simulate.json", "settling_time", true, false, read_motion},
};

}  // namespace

std::span<const SweepCommand> sweep_commands() {
  return kCommands;
}

const SweepCommand& sweep_command(std::string_view name, std::string_view field) {
  std::string names;
  for (const SweepCommand& c : kCommands) {
    if (c.name == name) return c;
    names += (names.empty() ? "" : ", ") + std::string(c.name);
  }
  throw InputError(std::string(field) + " must be one of " + names + " (got \"" + std::string(name) + "\")");
}

KeyCatalog base_catalog(const SweepCommand& command, std::string_view text, std::string_view source) {
  KeyCatalog catalog;
  const KeyCatalogScope scope(catalog);
  command.read(text, source);
  return catalog;
}

}  // namespace takt
