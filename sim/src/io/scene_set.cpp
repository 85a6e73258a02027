// --set key.path=value: one TOML value put into the scene table before validation.
// Contract: the value is TOML (a bare word is a string); intermediate tables are created; errors
// name --set.
#include <algorithm>
#include <cctype>

#include "io/scene_reader.hpp"

namespace chute::scene_io {

namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return std::string(s.substr(first, s.find_last_not_of(" \t") - first + 1));
}

bool word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

bool dotted_key(std::string_view key) {
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != key.npos)
    return false;
  return std::all_of(key.begin(), key.end(), [](char c) { return word_char(c) || c == '.'; });
}

bool bare_word(std::string_view value) {
  return !value.empty() && std::isalpha(static_cast<unsigned char>(value.front())) &&
         std::all_of(value.begin(), value.end(), [](char c) { return word_char(c) || c == '.'; });
}

[[noreturn]] void refuse(const std::string& key, const std::string& message) {
  throw InputError(std::string(set_source) + ": key '" + key + "': " + message);
}

toml::table parse_value(const std::string& key, const std::string& value) {
  if (value.empty() || value.find_first_of("\r\n") != std::string::npos)
    refuse(key, "expected one TOML value after '=', got '" + value + "'");
  try {
    return toml::parse(key + " = " + value, set_source);
  } catch (const toml::parse_error& e) {
    if (bare_word(value)) return toml::parse(key + " = \"" + value + "\"", set_source);
    refuse(key,
           "cannot read '" + value + "' as a TOML value (" + std::string(e.description()) + ")");
  }
}

// True when the parsed text is one chain of dotted keys ending in one value.
bool single_value(const toml::table& t) {
  if (t.size() != 1) return false;
  const auto* sub = t.cbegin()->second.as_table();
  return !sub || sub->is_inline() || single_value(*sub);
}

// Dotted-key tables merge into the scene's tables; any other value replaces what was there.
void merge(toml::table& into, toml::table& from) {
  for (auto&& [key, value] : from) {
    toml::node* old = into.get(key);
    auto* sub = value.as_table();
    if (old && old->is_table() && sub && !sub->is_inline()) {
      merge(*old->as_table(), *sub);
      continue;
    }
    value.visit([&, &key = key](auto& v) { into.insert_or_assign(key, std::move(v)); });
  }
}

}  // namespace

void apply_set(toml::table& root, const std::string& set) {
  const auto eq = set.find('=');
  const std::string key = trim(std::string_view(set).substr(0, eq));
  if (eq == std::string::npos || !dotted_key(key))
    throw InputError(std::string(set_source) + ": '" + set +
                     "': expected key.path=value, e.g. walls.bottom.p=0.5");
  toml::table value = parse_value(key, trim(std::string_view(set).substr(eq + 1)));
  if (!single_value(value)) refuse(key, "expected one TOML value after '='");
  merge(root, value);
}

}  // namespace chute::scene_io
