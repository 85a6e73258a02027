// SceneReader: reads one TOML table of a scene key by key and remembers which keys it read.
// Contract: every refusal throws InputError "FILE:LINE: key 'a.b': message"; finish() refuses
// unread keys.
#pragma once
#include <toml++/toml.h>

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "io/scene.hpp"

namespace chute::scene_io {

inline constexpr double inf = std::numeric_limits<double>::infinity();
inline constexpr std::string_view set_source = "--set";  // source name of --set values

// An interval of allowed values, with open or closed ends.
struct Range {
  double lo = -inf, hi = inf;
  bool lo_open = false, hi_open = false;
  bool contains(double x) const;
  std::string text() const;  // "must be > 0", "must be in [0, 1)"
};
inline constexpr Range any{};
inline constexpr Range positive{0.0, inf, true, false};
inline constexpr Range non_negative{0.0, inf, false, false};
inline constexpr Range unit{0.0, 1.0, false, false};

std::string format_number(double x);       // shortest round-trip text, always a TOML float
std::string format_plain(double x);        // shortest round-trip text, for messages
std::string format_brief(double x);        // three significant digits, for derived numbers
std::string show(const toml::node& node);  // a value as the user wrote it, for messages
std::string quoted(std::string_view s);    // "s", for names of the vocabulary

// "FILE:LINE: " for a node read from the scene file, "--set: " for one given by --set.
std::string where(const toml::node* node, const std::string& file);

class SceneReader {
 public:
  SceneReader(const toml::table& table, std::string path, const std::string& file);

  bool has(std::string_view key) const;
  std::string path(std::string_view key) const;  // dotted key for messages
  const std::string& file() const { return *file_; }
  const toml::table& raw() const { return *table_; }
  const toml::node* node(std::string_view key);  // marks the key read; null when absent

  double number(std::string_view key, double fallback, Range range);
  double required_number(std::string_view key, Range range);
  std::optional<double> optional_number(std::string_view key, Range range);
  std::int64_t integer(std::string_view key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi);
  std::int64_t required_integer(std::string_view key, std::int64_t lo, std::int64_t hi);
  bool boolean(std::string_view key, bool fallback);
  // Index of the string value in `names`; `fallback` is an index too.
  int choice(std::string_view key, int fallback, const std::vector<std::string_view>& names);
  // An array of exactly n numbers, each in range; `fallback` when absent (required if empty).
  std::vector<double> numbers(std::string_view key, std::size_t n, Range range,
                              const std::vector<double>& fallback = {});
  // An array of at least `min_size` numbers, each in range; required.
  std::vector<double> list(std::string_view key, Range range, std::size_t min_size = 1);
  std::string required_string(std::string_view key);
  std::optional<SceneReader> table(std::string_view key);

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  // Refuses keys not read: "unused key (why)" for those in `known`, "unknown key" otherwise, with
  // "; did you mean 'k'?" for the closest key k asked for or known, when close.
  void finish(std::initializer_list<std::string_view> known = {}, std::string_view why = {}) const;

 private:
  const toml::node& require(std::string_view key);
  double check(const toml::node& node, const std::string& key, Range range,
               const std::string& what) const;
  // "; did you mean 'k'?" for the key of `allowed` within edit distance
  // min(2, max(1, size / 3)) of `key`, the first of the closest; "" when none.
  std::string suggestion(std::string_view key,
                         const std::set<std::string, std::less<>>& allowed) const;
  const toml::table* table_;
  std::string path_;
  const std::string* file_;
  std::set<std::string, std::less<>> read_;
  mutable std::set<std::string, std::less<>> asked_;  // every key looked up: the table's keys
};

[[noreturn]] void fail_at(const toml::node* node, const std::string& file, const std::string& key,
                          const std::string& message);

// The scene vocabulary, indexed by the enums of core/grains.hpp (the names of laws and walls stand
// beside their enums in effects/).
inline const std::vector<std::string_view> form_names{"uniform", "one-sided", "gaussian"};
inline const std::vector<std::string_view> placement_names{"grow", "random"};

// Parts of parse_scene (scene_grains.cpp, scene_set.cpp, scene_observe.cpp).
void read_grains(SceneReader& top, Scene& scene);
void read_observe(SceneReader& top, Scene& scene);  // after [box] and [run]
void apply_set(toml::table& root, const std::string& set);

}  // namespace chute::scene_io
