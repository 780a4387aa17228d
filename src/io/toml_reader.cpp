#include "takt/io/toml_reader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "takt/error.hpp"

namespace takt {
namespace {

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    default:
      return "a date or time";
  }
}

double as_finite(const toml::node& node, const std::string& field) {
  double value;
  if (const auto* i = node.as_integer()) {
    value = double(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    value = f->get();
  } else {
    throw InputError(field + " must be a number (got " + type_name(node) + ")");
  }
  if (!std::isfinite(value))
    throw InputError(field + " must be a finite number (got " + format_number(value) + ")");
  return value;
}

thread_local KeyCatalog* open_catalog = nullptr;

}  // namespace

KeyCatalogScope::KeyCatalogScope(KeyCatalog& catalog) : previous_(open_catalog) {
  open_catalog = &catalog;
}

KeyCatalogScope::~KeyCatalogScope() {
  open_catalog = previous_;
}

void TomlReader::note(std::string_view key, KeyType type) {
  if (open_catalog != nullptr) open_catalog->types.insert_or_assign(field(key), type);
}

toml::table parse_toml(std::string_view text, std::string_view source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(std::string(source) + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
}

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TomlReader::TomlReader(const toml::table& table, std::string prefix)
    : table_(&table), prefix_(std::move(prefix)) {}

bool TomlReader::has(std::string_view key) const {
  return table_->contains(key);
}

std::optional<double> TomlReader::optional_number(std::string_view key) {
  note(key, KeyType::kNumber);
  const toml::node* node = table_->get(key);
  if (!node) return std::nullopt;
  used_.emplace(key);
  return as_finite(*node, field(key));
}

double TomlReader::number(std::string_view key) {
  if (auto value = optional_number(key)) return *value;
  throw InputError(field(key) + " is missing (a number is required)");
}

long long TomlReader::integer(std::string_view key) {
  note(key, KeyType::kInteger);
  const toml::node* node = table_->get(key);
  if (!node) throw InputError(field(key) + " is missing (an integer is required)");
  used_.emplace(key);
  if (const auto* i = node->as_integer()) return i->get();
  throw InputError(field(key) + " must be an integer (got " + type_name(*node) + ")");
}

std::string TomlReader::string(std::string_view key) {
  note(key, KeyType::kString);
  const toml::node* node = table_->get(key);
  if (!node) throw InputError(field(key) + " is missing (a string is required)");
  used_.emplace(key);
  if (const auto* s = node->as_string()) return s->get();
  throw InputError(field(key) + " must be a string (got " + type_name(*node) + ")");
}

std::string TomlReader::path(std::string_view key) {
  std::string value = string(key);
  note(key, KeyType::kPath);
  return value;
}

std::vector<double> TomlReader::numbers(std::string_view key) {
  note(key, KeyType::kOther);
  const toml::node* node = table_->get(key);
  if (!node) throw InputError(field(key) + " is missing (an array of numbers is required)");
  used_.emplace(key);
  const auto* array = node->as_array();
  if (!array) throw InputError(field(key) + " must be an array of numbers (got " + type_name(*node) + ")");
  std::vector<double> values;
  for (size_t i = 0; i < array->size(); ++i) {
    values.push_back(as_finite((*array)[i], field(key) + "[" + std::to_string(i) + "]"));
  }
  return values;
}

std::vector<std::string> TomlReader::strings(std::string_view key) {
  note(key, KeyType::kOther);
  const toml::node* node = table_->get(key);
  if (!node) throw InputError(field(key) + " is missing (an array of strings is required)");
  used_.emplace(key);
  const auto* array = node->as_array();
  if (!array) throw InputError(field(key) + " must be an array of strings (got " + type_name(*node) + ")");
  std::vector<std::string> values;
  for (size_t i = 0; i < array->size(); ++i) {
    const auto* s = (*array)[i].as_string();
    if (!s)
      throw InputError(field(key) + "[" + std::to_string(i) + "] must be a string (got " +
                       type_name((*array)[i]) + ")");
    values.push_back(s->get());
  }
  return values;
}

bool TomlReader::holds_array(std::string_view key) const {
  const toml::node* node = table_->get(key);
  return node != nullptr && node->is_array();
}

std::vector<std::vector<double>> TomlReader::number_rows(std::string_view key) {
  note(key, KeyType::kOther);
  const toml::node* node = table_->get(key);
  if (!node) throw InputError(field(key) + " is missing (an array of arrays of numbers is required)");
  used_.emplace(key);
  const auto* array = node->as_array();
  if (!array || array->empty())
    throw InputError(field(key) + " must be a non-empty array of arrays of numbers");
  std::vector<std::vector<double>> rows;
  for (size_t i = 0; i < array->size(); ++i) {
    const std::string at = field(key) + "[" + std::to_string(i) + "]";
    const auto* row = (*array)[i].as_array();
    if (!row) throw InputError(at + " must be an array of numbers (got " + type_name((*array)[i]) + ")");
    std::vector<double> values;
    for (size_t j = 0; j < row->size(); ++j)
      values.push_back(as_finite((*row)[j], at + "[" + std::to_string(j) + "]"));
    rows.push_back(std::move(values));
  }
  return rows;
}

const toml::node* TomlReader::node(std::string_view key) {
  note(key, KeyType::kOther);
  const toml::node* value = table_->get(key);
  if (value != nullptr) used_.emplace(key);
  return value;
}

std::vector<TomlReader> TomlReader::tables(std::string_view key) {
  note(key, KeyType::kOther);
  const toml::node* node = table_->get(key);
  if (!node) throw InputError(field(key) + " is missing (an array of tables is required)");
  used_.emplace(key);
  const auto* array = node->as_array();
  if (!array || array->empty()) {
    throw InputError(field(key) + " must be a non-empty array of tables ([[" + std::string(key) + "]])");
  }
  std::vector<TomlReader> out;
  for (size_t i = 0; i < array->size(); ++i) {
    const auto* t = (*array)[i].as_table();
    const std::string at = field(key) + "[" + std::to_string(i) + "]";
    if (!t) throw InputError(at + " must be a table");
    out.emplace_back(*t, at + ".");
  }
  return out;
}

std::optional<TomlReader> TomlReader::table(std::string_view key) {
  note(key, KeyType::kOther);
  const toml::node* node = table_->get(key);
  if (!node) return std::nullopt;
  used_.emplace(key);
  const auto* sub = node->as_table();
  if (!sub) throw InputError(field(key) + " must be a table (got " + type_name(*node) + ")");
  return TomlReader(*sub, field(key) + ".");
}

int TomlReader::integer_in(std::string_view key, long long lo, long long hi, long long fallback) {
  note(key, KeyType::kInteger);
  if (!has(key)) return int(fallback);
  const long long v = integer(key);
  if (v < lo || v > hi) {
    throw InputError(field(key) + " must be from " + std::to_string(lo) + " to " + std::to_string(hi) +
                     " (got " + std::to_string(v) + ")");
  }
  return int(v);
}

void TomlReader::reject_unknown(std::string_view context,
                                std::initializer_list<std::string_view> allowed) const {
  reject_unknown(context, std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

void TomlReader::reject_unknown(std::string_view context, std::span<const std::string_view> allowed) const {
  if (open_catalog != nullptr) open_catalog->tables[prefix_] = {allowed.begin(), allowed.end()};
  for (const std::string& key : used_) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      throw std::logic_error("the reader of '" + field(key) + "' read a key its allowed list lacks");
  }
  for (const auto& [key, node] : *table_) {
    if (used_.contains(key.str())) continue;
    // Worded only for the message: a table read without fault builds no text.
    std::string list = "(allowed: ";
    for (auto it = allowed.begin(); it != allowed.end(); ++it)
      list += (it == allowed.begin() ? "" : ", ") + std::string(*it);
    list += ")";
    throw InputError("unknown key '" + field(key.str()) + "' " +
                     (context.empty() ? list : std::string(context) + " " + list));
  }
}

std::optional<std::string> toml_kind(std::string_view toml_text) {
  try {
    const toml::table table = toml::parse(toml_text);
    return table["kind"].value<std::string>();
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

}  // namespace takt
