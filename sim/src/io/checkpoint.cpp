// Checkpoint layout: root attributes `format`, `scene`, `chute_version`, `git_commit`,
// `dimension`; /engine (the image, storage order, flat datasets; counters and clock as
// attributes; /engine/columns/<name> the per-grain columns, listed in its attribute `names`);
// /progress (attributes; /progress/at_warmup the counters); /observers/<name>.
#include "io/checkpoint.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <system_error>
#include <utility>

#include "io/version.hpp"

namespace chute {
namespace {

// 2: the counters under their /run names (core/counters.hpp), per-grain columns under
// /engine/columns.
const char* const kFormat = "chute checkpoint 2";

[[noreturn]] void corrupt(const H5Reader& r, const std::string& what) {
  throw InputError(r.file() + ": corrupt checkpoint: " + what);
}

// Every counter of the registry (core/counters.hpp) under its /run name, as it stands.
void write_counters(H5Writer& w, const std::string& g, const Counters& c) {
  w.group(g);
  for (const CounterEntry& e : kCounters) {
    if (e.count != nullptr)
      w.attr(g, std::string(e.name), static_cast<std::int64_t>(c.*e.count));
    else
      w.attr(g, std::string(e.name), c.*e.value);
  }
}

Counters read_counters(const H5Reader& r, const std::string& g) {
  Counters c;
  for (const CounterEntry& e : kCounters) {
    const std::string name(e.name);
    if (!r.has_attr(g, name)) corrupt(r, "no counter '" + g + "@" + name + "'");
    if (e.count != nullptr)
      c.*e.count = r.attr_int64(g, name);
    else
      c.*e.value = r.attr_double(g, name);
  }
  return c;
}

template <int D>
std::vector<double> flat(const std::vector<Vec<D>>& x) {
  std::vector<double> out;
  out.reserve(x.size() * D);
  for (const Vec<D>& p : x)
    for (int a = 0; a < D; ++a) out.push_back(p[a]);
  return out;
}

template <int D>
std::vector<Vec<D>> rows(const H5Reader& r, const std::string& path, int n) {
  std::vector<double> v(static_cast<std::size_t>(n) * D);
  r.fill(path, v);
  std::vector<Vec<D>> out(n);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < D; ++a) out[i][a] = v[static_cast<std::size_t>(i) * D + a];
  return out;
}

// "line K: 'a' here, 'b' in the checkpoint" for the first line where two texts differ.
std::string first_difference(const std::string& here, const std::string& there) {
  std::istringstream a(here), b(there);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(a, la)),
               gb = static_cast<bool>(std::getline(b, lb));
    if (!ga && !gb) return "the texts differ";
    if (!ga) la = "(end)";
    if (!gb) lb = "(end)";
    if (!ga || !gb || la != lb)
      return "resolved scene line " + std::to_string(line) + ": '" + la + "' here, '" + lb +
             "' in the checkpoint";
  }
}

}  // namespace

template <int D>
void write_checkpoint_state(H5Writer& w, const Scene& s, const EngineImage<D>& im) {
  w.attr("/", "format", kFormat);
  w.attr("/", "scene", s.resolved_toml);
  w.attr("/", "chute_version", std::string(CHUTE_VERSION));
  w.attr("/", "git_commit", std::string(git_describe()));
  w.attr("/", "dimension", static_cast<std::int64_t>(D));
  const hsize_t n = im.size();
  w.dataset("/engine/r", flat<D>(im.r), {n, D}, "a");
  w.dataset("/engine/v", flat<D>(im.v), {n, D}, "sqrt(g a)");
  w.dataset("/engine/R", im.R, {n}, "a");
  w.dataset("/engine/mass", im.mass, {n}, "M");
  std::string names;  // the per-grain columns, by name (core/columns.hpp)
  w.group("/engine/columns");
  for (const ImageColumn& c : im.columns) {
    const std::string path = "/engine/columns/" + c.name;
    w.dataset(path, c.values, {n}, c.units);
    w.attr(path, "initial", c.initial);
    w.attr(path, "clock", static_cast<std::int64_t>(c.clock));
    names += (names.empty() ? "" : " ") + c.name;
  }
  w.attr("/engine/columns", "names", names);
  w.dataset("/engine/id", std::vector<std::int64_t>(im.id.begin(), im.id.end()), {n}, "1");
  w.dataset("/engine/count", std::vector<std::uint64_t>(im.count.begin(), im.count.end()), {n},
            "count");
  w.dataset("/engine/resting", std::vector<std::int64_t>(im.resting.begin(), im.resting.end()), {n},
            "1");
  w.attr("/engine", "origin", im.origin);
  w.attr("/engine", "stuck_check_time", im.stuck_check_time);
  write_counters(w, "/engine/counters", im.counters);
  std::vector<double> momentum;
  std::vector<std::int64_t> counts;
  for (const FaceTally& t : im.tally) {
    momentum.insert(momentum.end(), t.momentum.begin(), t.momentum.end());
    counts.insert(counts.end(), {t.hits, t.rests, t.transmitted});
  }
  w.dataset("/engine/tally_momentum", momentum, {6, 3}, "M sqrt(g a)");
  w.dataset("/engine/tally_counts", counts, {6, 3}, "count");
}

void write_progress(H5Writer& w, const Progress& p) {
  w.group("/progress");
  w.attr("/progress", "measuring", static_cast<std::int64_t>(p.measuring));
  w.attr("/progress", "next_sample", p.next_sample);
  w.attr("/progress", "log_rows", p.log_rows);
  w.attr("/progress", "prepare_seconds", p.prepare_seconds);
  w.attr("/progress", "wall_seconds", p.wall_seconds);
  w.attr("/progress", "measured_seconds", p.measured_seconds);
  write_counters(w, "/progress/at_warmup", p.at_warmup);
  w.attr("/progress", "waiting_at_warmup", p.waiting_at_warmup);
  w.attr("/progress", "waiting_mass_at_warmup", p.waiting_mass_at_warmup);
  const hsize_t k = p.waiting_t.size();
  w.dataset("/progress/waiting_t", p.waiting_t, {k}, "sqrt(a/g)");
  w.dataset("/progress/waiting_n", p.waiting_n, {k}, "count");
}

H5Reader open_checkpoint(const std::string& path, const Scene& s) {
  H5Reader r(path);
  std::string format;
  try {  // an output's `format` is its integer layout version, not a string
    if (r.has_attr("/", "format")) format = r.attr_string("/", "format");
  } catch (const InputError&) {
  }
  if (format.rfind("chute checkpoint ", 0) != 0)
    throw InputError(path + ": not a chute checkpoint (no root attribute format = '" +
                     std::string(kFormat) + "')");
  if (format != kFormat)
    throw InputError(path + ": checkpoint written by another build of chute (format '" + format +
                     "', this build reads '" + kFormat + "'): remove it to run from the start");
  const std::string commit = r.has_attr("/", "git_commit") ? r.attr_string("/", "git_commit") : "";
  if (commit != git_describe())
    throw InputError(path + ": checkpoint written by another build of chute (commit '" + commit +
                     "', this is '" + git_describe() + "'): remove it to run from the start");
  const std::string scene = r.attr_string("/", "scene");
  if (scene != s.resolved_toml)
    throw InputError(path + ": checkpoint of another scene than " + s.file + " (" +
                     first_difference(s.resolved_toml, scene) + ")");
  return r;
}

template <int D>
EngineImage<D> read_image(const H5Reader& r, int n) {
  if (r.attr_int64("/", "dimension") != D) corrupt(r, "dimension differs from the scene's");
  EngineImage<D> im;
  im.r = rows<D>(r, "/engine/r", n);
  im.v = rows<D>(r, "/engine/v", n);
  for (auto* x : {&im.R, &im.mass}) x->resize(n);
  r.fill("/engine/R", im.R);
  r.fill("/engine/mass", im.mass);
  std::istringstream names(r.attr_string("/engine/columns", "names"));
  for (std::string name; names >> name;) {
    const std::string path = "/engine/columns/" + name;
    ImageColumn& c = im.columns.emplace_back();
    c.name = name;
    c.values.resize(n);
    r.fill(path, c.values);
    c.initial = r.attr_double(path, "initial");
    c.clock = r.attr_int64(path, "clock") != 0;
    c.units = r.attr_string(path, "units");
  }
  std::vector<std::int64_t> id(n), resting(n);
  std::vector<std::uint64_t> count(n);
  r.fill("/engine/id", id);
  r.fill("/engine/count", count);
  r.fill("/engine/resting", resting);
  std::vector<char> seen(n, 0);
  for (int i = 0; i < n; ++i) {
    if (id[i] < 0 || id[i] >= n || seen[id[i]]++) corrupt(r, "'/engine/id' is not a permutation");
    if (count[i] > 0xFFFFFFFFu || resting[i] < 0 || resting[i] > 3)
      corrupt(r, "'/engine/count' or '/engine/resting' out of range");
  }
  im.id.assign(id.begin(), id.end());
  im.count.assign(count.begin(), count.end());
  im.resting.assign(resting.begin(), resting.end());
  im.origin = r.attr_double("/engine", "origin");
  im.stuck_check_time = r.attr_double("/engine", "stuck_check_time");
  im.counters = read_counters(r, "/engine/counters");
  std::vector<double> momentum(18);
  std::vector<std::int64_t> counts(18);
  r.fill("/engine/tally_momentum", momentum);
  r.fill("/engine/tally_counts", counts);
  for (int f = 0; f < 6; ++f) {
    FaceTally& t = im.tally[f];
    std::copy_n(momentum.begin() + 3 * f, 3, t.momentum.begin());
    t.hits = counts[3 * f];
    t.rests = counts[3 * f + 1];
    t.transmitted = counts[3 * f + 2];
  }
  return im;
}

Progress read_progress(const H5Reader& r) {
  Progress p;
  p.measuring = r.attr_int64("/progress", "measuring") != 0;
  p.next_sample = r.attr_int64("/progress", "next_sample");
  p.log_rows = r.attr_int64("/progress", "log_rows");
  p.prepare_seconds = r.attr_double("/progress", "prepare_seconds");
  p.wall_seconds = r.attr_double("/progress", "wall_seconds");
  p.measured_seconds = r.attr_double("/progress", "measured_seconds");
  p.at_warmup = read_counters(r, "/progress/at_warmup");
  p.waiting_at_warmup = r.attr_double("/progress", "waiting_at_warmup");
  p.waiting_mass_at_warmup = r.attr_double("/progress", "waiting_mass_at_warmup");
  p.waiting_t = r.doubles("/progress/waiting_t");
  p.waiting_n = r.doubles("/progress/waiting_n");
  if (p.waiting_n.size() != p.waiting_t.size())
    corrupt(r, "'/progress/waiting_*' differ in length");
  if (p.next_sample < 0 || p.log_rows < 0) corrupt(r, "'/progress' out of range");
  return p;
}

void remove_checkpoint(const std::string& output) {
  std::error_code ec;
  for (const std::string& f :
       {checkpoint_path(output), checkpoint_path(output) + ".tmp", journal_path(output)})
    std::filesystem::remove(f, ec);
}

template void write_checkpoint_state<2>(H5Writer&, const Scene&, const EngineImage<2>&);
template void write_checkpoint_state<3>(H5Writer&, const Scene&, const EngineImage<3>&);
template EngineImage<2> read_image<2>(const H5Reader&, int);
template EngineImage<3> read_image<3>(const H5Reader&, int);

}  // namespace chute
