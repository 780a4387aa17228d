#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "takt/error.hpp"
#include "takt/io/toml_text.hpp"
#include "takt/sweep/case_file.hpp"
#include "takt/sweep/sweep_command.hpp"
#include "takt/sweep/sweep_spec.hpp"

namespace takt {
namespace {

constexpr std::string_view kSweepKind = "sweep";
constexpr int kLeastGridCount = 2;  // a range's grid includes both its ends

// One scalar of a TOML array or table as a sweep value; InputError naming `field` otherwise.
SweepValue scalar_value(const toml::node& node, const std::string& field) {
  if (const auto* i = node.as_integer()) return i->get();
  if (const auto* f = node.as_floating_point()) {
    if (!std::isfinite(f->get())) throw InputError(field + " must be finite");
    return f->get();
  }
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* b = node.as_boolean()) return b->get();
  throw InputError(field + " must be a number, a string or a boolean");
}

// The value as the key's type takes it: a whole number for an integer key (60.0 reads as 60).
SweepValue typed_value(const SweepValue& value, const BaseKey& key, const std::string& field) {
  if (!key.type) return value;
  const auto* whole = std::get_if<long long>(&value);
  const auto* number = std::get_if<double>(&value);
  switch (*key.type) {
    case KeyType::kInteger:
      if (whole) return value;
      if (number && std::floor(*number) == *number && std::abs(*number) < 0x1p53) return (long long)(*number);
      throw InputError(field + ": " + key.key + " takes an integer (got " + value_text(value) + ")");
    case KeyType::kNumber:
      if (whole || number) return value;
      throw InputError(field + ": " + key.key + " takes a number (got " + value_text(value) + ")");
    case KeyType::kString:
    case KeyType::kPath:
      if (std::holds_alternative<std::string>(value)) return value;
      throw InputError(field + ": " + key.key + " takes a string (got " + value_text(value) + ")");
    default:
      throw InputError(field + ": " + key.key + " takes an array or a table, not one value");
  }
}

std::pair<double, double> read_range(TomlReader& vary, const BaseKey& key) {
  const std::vector<double> ends = vary.numbers("range");
  if (ends.size() != 2) throw InputError(vary.field("range") + " must be [low, high]");
  if (!(ends[0] < ends[1]))
    throw InputError(vary.field("range") + " is empty: its low end must be below its high end (got [" +
                     format_number(ends[0]) + ", " + format_number(ends[1]) + "])");
  if (key.type && *key.type != KeyType::kNumber && *key.type != KeyType::kInteger)
    throw InputError(vary.field("range") + ": " + key.key + " does not take a number");
  if (key.type == KeyType::kInteger && (std::floor(ends[0]) != ends[0] || std::floor(ends[1]) != ends[1]))
    throw InputError(vary.field("range") + ": " + key.key +
                     " takes integers, so the range's ends must be whole");
  return {ends[0], ends[1]};
}

// A range's evenly spaced grid points, ends included; an integer key's rounded to whole numbers.
std::vector<SweepValue> grid_points(std::pair<double, double> range, int count, const BaseKey& key) {
  std::vector<SweepValue> points;
  for (int k = 0; k < count; ++k) {
    const double x =
        k + 1 == count ? range.second : range.first + (range.second - range.first) * k / (count - 1);
    if (key.type == KeyType::kInteger) {
      points.emplace_back(std::llround(x));
    } else {
      points.emplace_back(x);
    }
  }
  return points;
}

std::vector<SweepValue> read_values(TomlReader& vary, const BaseKey& key) {
  const toml::node* node = vary.node("values");
  const toml::array* array = node ? node->as_array() : nullptr;
  if (array == nullptr || array->empty())
    throw InputError(vary.field("values") + " must be a non-empty array");
  std::vector<SweepValue> values;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::string at = vary.field("values") + "[" + std::to_string(i) + "]";
    values.push_back(typed_value(scalar_value((*array)[i], at), key, at));
  }
  return values;
}

SweepAxis read_axis(TomlReader& vary, SamplingKind sampling, std::string_view base_text,
                    const toml::table& base, const KeyCatalog& catalog) {
  SweepAxis axis;
  axis.key = locate_base_key(vary.string("key"), base_text, base, catalog, vary.field("key"));
  const bool latin = sampling == SamplingKind::kLatinHypercube;
  if (vary.has("values") == vary.has("range"))
    throw InputError(vary.field("values") + ": give values or a range (with a count), one of the two");
  if (vary.has("values")) {
    if (latin) throw InputError(vary.field("values") + ": latin-hypercube sampling takes a range only");
    axis.values = read_values(vary, axis.key);
    vary.reject_unknown("in a [[vary]] with values", {"key", "values"});
    return axis;
  }
  axis.range = read_range(vary, axis.key);
  if (latin) {
    vary.reject_unknown("in a [[vary]] of latin-hypercube sampling", {"key", "range"});
    return axis;
  }
  const int count = vary.integer_in("count", 1, std::numeric_limits<int>::max(), 0);
  if (count < kLeastGridCount)
    throw InputError(vary.field("count") +
                     " must be at least 2 for a grid over a range (its ends are included)" +
                     (vary.has("count") ? std::string() : ": it is missing"));
  axis.values = grid_points(*axis.range, count, axis.key);
  vary.reject_unknown("in a [[vary]] with a range", {"key", "range", "count"});
  return axis;
}

Sampling read_sampling(TomlReader& root) {
  Sampling sampling;
  auto table = root.table("sampling");
  if (!table) return sampling;
  sampling.kind = table->choice("kind", kSamplingKinds);
  if (sampling.kind == SamplingKind::kLatinHypercube) {
    if (!table->has("count"))
      throw InputError(table->field("count") + " is missing (latin-hypercube draws that many cases)");
    sampling.count = table->integer_in("count", 1, std::numeric_limits<int>::max(), 0);
  }
  if (table->has("seed")) {
    const long long seed = table->integer("seed");
    if (seed < 0)
      throw InputError(table->field("seed") + " must be 0 or more (got " + std::to_string(seed) + ")");
    sampling.seed = std::uint64_t(seed);
  }
  table->reject_unknown("in [sampling]",
                        sampling.kind == SamplingKind::kGrid
                            ? std::initializer_list<std::string_view>{"kind", "seed"}
                            : std::initializer_list<std::string_view>{"kind", "count", "seed"});
  return sampling;
}

std::vector<SweepArg> read_args(TomlReader& root) {
  std::vector<SweepArg> args;
  const toml::node* node = root.node("args");
  if (node == nullptr) return args;
  const toml::table* table = node->as_table();
  if (table == nullptr) throw InputError("args must be a table of the command's options");
  for (const auto& [name, value] : *table) {
    const std::string field = "args." + std::string(name.str());
    if (name.str() == "out") throw InputError(field + ": the sweep gives each case its own --out");
    if (name.str().empty() || name.str().front() == '-')
      throw InputError(field + ": name the option without its dashes (route, not --route)");
    args.push_back({std::string(name.str()), scalar_value(value, field)});
  }
  return args;
}

// The base file, read as the command reads it: its text and what its reader asks of it.
struct BaseFile {
  std::string text;
  toml::table table;
  KeyCatalog catalog;
};

// The reader's name of a key ("station[1].theta") as a sweep writes it ("station.1.theta").
std::string dotted(const std::string& field) {
  std::string key;
  for (const char c : field) {
    if (c == '[') {
      key += '.';
    } else if (c != ']') {
      key += c;
    }
  }
  return key;
}

// The base's keys that name files and that the sweep does not vary, with their values.
std::vector<std::pair<BaseKey, std::string>> file_keys(const BaseFile& base,
                                                       const std::vector<SweepAxis>& vary) {
  std::vector<std::pair<BaseKey, std::string>> keys;
  for (const auto& entry : base.catalog.types) {
    const std::string& field = entry.first;
    const auto value = toml::at_path(base.table, field).value<std::string>();
    if (entry.second != KeyType::kPath || !value) continue;
    if (std::any_of(vary.begin(), vary.end(), [&](const SweepAxis& a) { return a.key.field == field; }))
      continue;
    keys.emplace_back(locate_base_key(dotted(field), base.text, base.table, base.catalog, "base"), *value);
  }
  return keys;
}

BaseFile read_base(const SweepCommand& command, const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError("base: " + path.string() + " does not exist");
  BaseFile base{read_text_file(path), {}, {}};
  base.table = parse_toml(base.text, path.string());
  try {
    base.catalog = base_catalog(command, base.text, path.string());
  } catch (const InputError& e) {
    throw InputError(std::string("base: the ") + std::string(command.name) +
                     " command refuses it: " + e.what());
  }
  return base;
}

}  // namespace

std::string toml_literal(const SweepValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) return toml_string(*s);
  if (const auto* d = std::get_if<double>(&value)) {
    std::string text = format_number(*d);
    if (text.find_first_of(".eE") == std::string::npos) text += ".0";  // a TOML float
    return text;
  }
  return value_text(value);
}

std::string value_text(const SweepValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  if (const auto* d = std::get_if<double>(&value)) return format_number(*d);
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return std::to_string(std::get<long long>(value));
}

SweepSpec parse_sweep_spec(std::string_view toml_text, const std::filesystem::path& source) {
  return read_toml(toml_text, source.string(), [&](TomlReader& root) {
    if (root.string("kind") != kSweepKind) throw InputError("kind must be \"sweep\"");
    SweepSpec spec;
    spec.folder = source.parent_path();
    spec.base = root.string("base");
    const SweepCommand& command = sweep_command(root.string("command"), "command");
    spec.command = command.name;
    spec.args = read_args(root);
    spec.plot = root.has("plot") ? root.string("plot") : std::string(command.headline);
    if (const auto timeout = root.optional_number("timeout")) {
      if (!(*timeout > 0.0))
        throw InputError("timeout must be above 0 s (got " + format_number(*timeout) + ")");
      spec.timeout = timeout;
    }
    spec.sampling = read_sampling(root);
    const BaseFile base = read_base(command, spec.folder / spec.base);
    spec.base_text = base.text;
    for (TomlReader vary : root.tables("vary"))
      spec.vary.push_back(read_axis(vary, spec.sampling.kind, base.text, base.table, base.catalog));
    for (std::size_t i = 0; i < spec.vary.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (spec.vary[i].key.field == spec.vary[j].key.field)
          throw InputError("vary[" + std::to_string(i) + "].key: " + spec.vary[i].key.key +
                           " is varied already");
      }
    }
    spec.file_keys = file_keys(base, spec.vary);
    root.reject_unknown("in a sweep file",
                        {"kind", "base", "command", "args", "plot", "timeout", "vary", "sampling"});
    return spec;
  });
}

SweepSpec load_sweep_spec(const std::filesystem::path& path) {
  return parse_sweep_spec(read_text_file(path), path);
}

}  // namespace takt
