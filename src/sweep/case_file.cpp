#include "takt/sweep/case_file.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "takt/error.hpp"

namespace takt {
namespace {

std::vector<std::string> split_key(std::string_view key) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = key.find('.', from);
    parts.emplace_back(key.substr(from, dot == std::string_view::npos ? std::string_view::npos : dot - from));
    if (dot == std::string_view::npos) return parts;
    from = dot + 1;
  }
}

bool is_index(const std::string& part) {
  return !part.empty() && std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The byte offset of a source position: toml++ counts a line's columns in code points.
std::size_t byte_offset(std::string_view text, const toml::source_position& at) {
  std::size_t offset = 0;
  for (toml::source_index line = 1; line < at.line; ++line) offset = text.find('\n', offset) + 1;
  for (toml::source_index column = 1; column < at.column; ++column) {
    ++offset;  // past one code point: its lead byte and its continuation bytes
    while (offset < text.size() && (static_cast<unsigned char>(text[offset]) & 0xC0) == 0x80) ++offset;
  }
  return offset;
}

// The element of an array of tables that a key's part names: by `name`, else by index.
const toml::table* array_element(const toml::array& array, const std::string& part, std::size_t& index) {
  for (std::size_t i = 0; i < array.size(); ++i) {
    const auto* t = array[i].as_table();
    if (t != nullptr && (*t)["name"].value<std::string>() == part) {
      index = i;
      return t;
    }
  }
  if (!is_index(part) || std::stoull(part) >= array.size()) return nullptr;
  index = std::stoull(part);
  return array[index].as_table();
}

// Where a new line for a key of this table goes: after its [header] line, or at the top for the root.
std::size_t new_line_offset(std::string_view text, const toml::table& table, bool root,
                            const std::string& name, std::string_view field) {
  if (root) return 0;
  const std::size_t header = byte_offset(text, table.source().begin);
  if (table.is_inline() || header >= text.size() || text[header] != '[')
    throw InputError(std::string(field) + ": the base file leaves " + name +
                     " at its default in a table without a [header] line: set it in the base file");
  const std::size_t eol = text.find('\n', header);
  return eol == std::string_view::npos ? text.size() : eol + 1;
}

}  // namespace

BaseKey locate_base_key(std::string_view key, std::string_view base_text, const toml::table& base,
                        const KeyCatalog& catalog, std::string_view field) {
  const std::vector<std::string> parts = split_key(key);
  const std::string at = std::string(field) + ": " + std::string(key);
  const toml::table* table = &base;
  std::string prefix;  // the reader's prefix of `table`: "", "robot.", "station[1]."
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const toml::node* child = table->get(parts[i]);
    if (child == nullptr) throw InputError(at + ": the base file has no table " + prefix + parts[i]);
    if (const auto* array = child->as_array()) {
      if (i + 2 >= parts.size())
        throw InputError(at + ": " + prefix + parts[i] +
                         " is an array of tables: name an element (its name or index)");
      std::size_t index = 0;
      table = array_element(*array, parts[i + 1], index);
      if (table == nullptr)
        throw InputError(at + ": the base file has no " + prefix + parts[i] + " named or numbered " +
                         parts[i + 1]);
      prefix += parts[i] + "[" + std::to_string(index) + "].";
      ++i;
    } else if (const auto* sub = child->as_table()) {
      table = sub;
      prefix += parts[i] + ".";
    } else {
      throw InputError(at + ": " + prefix + parts[i] + " is a value, not a table");
    }
  }
  const std::string& name = parts.back();
  const auto allowed = catalog.tables.find(prefix);
  if (allowed == catalog.tables.end() ||
      std::find(allowed->second.begin(), allowed->second.end(), name) == allowed->second.end())
    throw InputError(at + ": not a key of the base file's format");
  BaseKey out{std::string(key), prefix + name, std::nullopt, 0, 0, name};
  if (const auto type = catalog.types.find(out.field); type != catalog.types.end()) out.type = type->second;
  if (out.type == KeyType::kOther) throw InputError(at + ": takes an array or a table, not one value");
  if (const toml::node* value = table->get(name)) {
    if (value->is_table() || value->is_array())
      throw InputError(at + ": takes an array or a table, not one value");
    out.begin = byte_offset(base_text, value->source().begin);
    out.end = byte_offset(base_text, value->source().end);
  } else {
    out.begin = out.end = new_line_offset(base_text, *table, prefix.empty(), name, at);
  }
  return out;
}

std::string case_text(std::string_view base_text, std::span<const BaseKey> keys,
                      std::span<const SweepValue> values) {
  std::vector<std::size_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  // From the end of the text back, so that each edit leaves the offsets before it valid.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return keys[a].begin > keys[b].begin; });
  std::string text(base_text);
  for (const std::size_t i : order) {
    const BaseKey& k = keys[i];
    const std::string literal = toml_literal(values[i]);
    if (k.begin == k.end) {
      text.insert(k.begin, k.name + " = " + literal + "\n");
    } else {
      text.replace(k.begin, k.end - k.begin, literal);
    }
  }
  return text;
}

}  // namespace takt
