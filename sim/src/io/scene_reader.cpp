// SceneReader: typed, range-checked reads of one TOML table, with file:line messages.
// Contract: numbers are finite doubles (integers accepted); integers, booleans, strings are strict.
#include "io/scene_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace chute::scene_io {

namespace {

// Optimal string alignment distance: insertions, deletions, substitutions, adjacent swaps.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

bool Range::contains(double x) const {
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Range::text() const {
  if (hi == inf) return std::string("must be ") + (lo_open ? "> " : ">= ") + format_plain(lo);
  return std::string("must be in ") + (lo_open ? "(" : "[") + format_plain(lo) + ", " +
         format_plain(hi) + (hi_open ? ")" : "]");
}

std::string format_brief(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string format_plain(double x) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, x).ptr;
  return std::string(buf, end);
}

std::string format_number(double x) {
  std::string s = format_plain(x);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string quoted(std::string_view s) {
  std::string out(1, '"');
  out.append(s);
  out.push_back('"');
  return out;
}

std::string show(const toml::node& node) {
  if (auto v = node.as_integer()) return std::to_string(v->get());
  if (auto v = node.as_floating_point()) return format_number(v->get());
  if (auto v = node.as_string()) return quoted(v->get());
  if (auto v = node.as_boolean()) return v->get() ? "true" : "false";
  if (node.is_array()) return "an array";
  if (node.is_table()) return "a table";
  return "a date or time";
}

std::string where(const toml::node* node, const std::string& file) {
  if (node) {
    const auto& src = node->source();
    if (src.path && *src.path == set_source) return std::string(set_source) + ": ";
    if (src.begin.line > 0) return file + ":" + std::to_string(src.begin.line) + ": ";
  }
  return file + ": ";
}

void fail_at(const toml::node* node, const std::string& file, const std::string& key,
             const std::string& message) {
  throw InputError(where(node, file) + "key '" + key + "': " + message);
}

SceneReader::SceneReader(const toml::table& table, std::string path, const std::string& file)
    : table_(&table), path_(std::move(path)), file_(&file) {}

bool SceneReader::has(std::string_view key) const {
  asked_.emplace(key);
  return table_->contains(key);
}

std::string SceneReader::path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const toml::node* SceneReader::node(std::string_view key) {
  asked_.emplace(key);
  const toml::node* n = table_->get(key);
  if (n) read_.emplace(key);
  return n;
}

void SceneReader::fail(std::string_view key, const std::string& message) const {
  const toml::node* n = table_->get(key);
  const toml::node* at = n ? n : path_.empty() ? nullptr : table_;  // the root has no line
  fail_at(at, *file_, path(key), message);
}

const toml::node& SceneReader::require(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) fail(key, "required key is missing");
  return *n;
}

double SceneReader::check(const toml::node& n, const std::string& key, Range range,
                          const std::string& what) const {
  double x = 0.0;
  if (auto i = n.as_integer()) {
    x = static_cast<double>(i->get());
  } else if (auto f = n.as_floating_point()) {
    x = f->get();
  } else {
    fail_at(&n, *file_, key, what + "must be a number, got " + show(n));
  }
  if (!std::isfinite(x)) fail_at(&n, *file_, key, what + "must be a finite number, got " + show(n));
  if (!range.contains(x)) fail_at(&n, *file_, key, what + range.text() + ", got " + show(n));
  return x;
}

double SceneReader::number(std::string_view key, double fallback, Range range) {
  const toml::node* n = node(key);
  return n ? check(*n, path(key), range, "") : fallback;
}

double SceneReader::required_number(std::string_view key, Range range) {
  return check(require(key), path(key), range, "");
}

std::optional<double> SceneReader::optional_number(std::string_view key, Range range) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  return check(*n, path(key), range, "");
}

std::int64_t SceneReader::required_integer(std::string_view key, std::int64_t lo, std::int64_t hi) {
  const toml::node& n = require(key);
  auto i = n.as_integer();
  if (!i) fail(key, "must be an integer, got " + show(n));
  const std::int64_t v = i->get();
  if (v < lo || v > hi) {
    const std::string allowed = hi == std::numeric_limits<std::int64_t>::max()
                                    ? ">= " + std::to_string(lo)
                                    : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    fail(key, "must be " + allowed + ", got " + std::to_string(v));
  }
  return v;
}

std::int64_t SceneReader::integer(std::string_view key, std::int64_t fallback, std::int64_t lo,
                                  std::int64_t hi) {
  return has(key) ? required_integer(key, lo, hi) : fallback;
}

bool SceneReader::boolean(std::string_view key, bool fallback) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  auto b = n->as_boolean();
  if (!b) fail(key, "must be a boolean (true or false), got " + show(*n));
  return b->get();
}

int SceneReader::choice(std::string_view key, int fallback,
                        const std::vector<std::string_view>& names) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  auto s = n->as_string();
  const auto it = s ? std::find(names.begin(), names.end(), s->get()) : names.end();
  if (it == names.end()) {
    std::string list;
    for (auto name : names) list += (list.empty() ? "\"" : ", \"") + std::string(name) + "\"";
    fail(key, "must be one of " + list + ", got " + show(*n));
  }
  return static_cast<int>(it - names.begin());
}

std::vector<double> SceneReader::numbers(std::string_view key, std::size_t n, Range range,
                                         const std::vector<double>& fallback) {
  if (!has(key) && !fallback.empty()) return fallback;
  const toml::node& node = require(key);
  const std::string shape = "must be an array of " + std::to_string(n) + " numbers, got ";
  auto a = node.as_array();
  if (!a) fail(key, shape + show(node));
  if (a->size() != n) fail(key, shape + std::to_string(a->size()) + " entries");
  std::vector<double> out;
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(check(*a->get(k), path(key), range, "entry " + std::to_string(k) + " "));
  return out;
}

std::vector<double> SceneReader::list(std::string_view key, Range range, std::size_t min_size) {
  const toml::node& node = require(key);
  auto a = node.as_array();
  if (!a) fail(key, "must be an array of numbers, got " + show(node));
  if (a->size() < min_size)
    fail(key, "must have at least " + std::to_string(min_size) +
                  (min_size == 1 ? " entry" : " entries") + ", got " + std::to_string(a->size()));
  std::vector<double> out;
  for (std::size_t k = 0; k < a->size(); ++k)
    out.push_back(check(*a->get(k), path(key), range, "entry " + std::to_string(k) + " "));
  return out;
}

std::string SceneReader::required_string(std::string_view key) {
  const toml::node& n = require(key);
  auto s = n.as_string();
  if (!s) fail(key, "must be a string, got " + show(n));
  return s->get();
}

std::optional<SceneReader> SceneReader::table(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_table()) fail(key, "must be a table, got " + show(*n));
  return SceneReader(*n->as_table(), path(key), *file_);
}

void SceneReader::finish(std::initializer_list<std::string_view> known,
                         std::string_view why) const {
  const toml::node* first = nullptr;
  std::string first_key;
  for (auto&& [k, v] : *table_) {
    if (read_.count(k.str())) continue;
    const auto line = v.source().begin.line;
    if (!first || (line > 0 && line < first->source().begin.line)) {
      first = &v;
      first_key = std::string(k.str());
    }
  }
  if (!first) return;
  const bool is_known = std::find(known.begin(), known.end(), first_key) != known.end();
  if (is_known) fail(first_key, "unused key " + std::string(why));
  std::set<std::string, std::less<>> allowed(known.begin(), known.end());
  allowed.insert(asked_.begin(), asked_.end());
  fail(first_key, "unknown key" + suggestion(first_key, allowed));
}

std::string SceneReader::suggestion(std::string_view key,
                                    const std::set<std::string, std::less<>>& allowed) const {
  const std::size_t most = std::min<std::size_t>(2, std::max<std::size_t>(1, key.size() / 3));
  std::string best;
  std::size_t best_distance = most + 1;
  for (const std::string& name : allowed) {
    const std::size_t d = edit_distance(key, name);
    if (d < best_distance) {
      best = name;
      best_distance = d;
    }
  }
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

}  // namespace chute::scene_io
