// to_toml: a Scene written back as TOML with every default explicit (the resolved scene).
// Contract: parse_scene() of the text gives the same Scene; keys only where the scene reads them.
#include <sstream>
#include <utility>

#include "io/scene_reader.hpp"

namespace chute {
using namespace scene_io;

namespace {

using Entries = std::vector<std::pair<std::string, std::string>>;

std::string list(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + format_number(v[k]);
  return out + "]";
}

Entries law_entries(const RestitutionSpec& r) {
  Entries e{{"law", quoted(law_names[static_cast<int>(r.law)])}};
  if (r.law == LawKind::constant) e.emplace_back("mu", format_number(r.mu));
  if (r.law == LawKind::velocity_dependent) {
    e.emplace_back("mu0", format_number(r.mu0));
    e.emplace_back("v0", format_number(r.v0));
    e.emplace_back("exponent", format_number(r.exponent));
  }
  if (r.law != LawKind::elastic) {
    e.emplace_back("elastic_below", format_number(r.elastic_below));
    if (r.tc) e.emplace_back("tc", format_number(*r.tc));
  }
  return e;
}

void section(std::ostream& out, std::string_view name, const Entries& entries) {
  out << "\n[" << name << "]\n";
  for (const auto& [key, value] : entries) out << key << " = " << value << "\n";
}

void wall(std::ostream& out, std::string_view face, const WallSpec& w) {
  Entries e{{"type", quoted(wall_names[static_cast<int>(w.kind)])}};
  if (w.kind == WallKind::lossy) e.emplace_back("loss", format_number(w.loss));
  if (w.kind == WallKind::sieve) {
    e.emplace_back("p", format_number(w.p));
    e.emplace_back("drop", format_number(w.drop));
    e.emplace_back("entry_depth", format_number(w.entry_depth));
    e.emplace_back("reentry", quoted(reentry_names[static_cast<int>(w.reentry)]));
  }
  if (w.kind != WallKind::periodic) {
    if (w.restitution) {
      std::string inline_table;
      for (const auto& [key, value] : law_entries(*w.restitution))
        inline_table += (inline_table.empty() ? "{ " : ", ") + key + " = " + value;
      e.emplace_back("restitution", inline_table + " }");
    }
    e.emplace_back("rest_speed", format_number(w.rest_speed));
  }
  section(out, "walls." + std::string(face), e);
}

void observe(std::ostream& out, const ObserveSpec& o) {
  if (const auto& p = o.profiles) {
    Entries e{{"dy", format_number(p->dy)}, {"every", format_number(p->every)}};
    // block = 0 (none) is not written: a scene without blocks resolves without the key.
    if (p->block > 0.0) e.emplace_back("block", format_number(p->block));
    section(out, "observe.profiles", e);
  }
  if (const auto& w = o.width)
    section(out, "observe.width",
            {{"heights", list(w->heights)},
             {"half_height", format_number(w->half_height)},
             {"dx", format_number(w->dx)},
             {"every", format_number(w->every)}});
  if (const auto& c = o.collision_times) {
    section(out, "observe.collision_times",
            {{"tau_min", format_number(c->tau_min)},
             {"tau_max", format_number(c->tau_max)},
             {"per_decade", std::to_string(c->per_decade)},
             {"linear_max", format_number(c->linear_max)},
             {"linear_bins", std::to_string(c->linear_bins)},
             {"impulse_min", format_number(c->impulse_min)},
             {"impulse_max", format_number(c->impulse_max)},
             {"blocks", std::to_string(c->blocks)},
             {"cutoffs", list(c->cutoffs)}});
    for (const auto& r : c->regions)
      out << "\n[[observe.collision_times.region]]\nname = " << quoted(r.name)
          << "\nx = " << list(r.x) << "\ny = " << list(r.y) << "\n";
  }
  if (const auto& sn = o.snapshots) section(out, "observe.snapshots", {{"times", list(sn->times)}});
}

}  // namespace

std::string to_toml(const Scene& s) {
  std::ostringstream out;
  out << "# resolved scene: every default explicit\n";
  out << "dimension = " << s.dimension << "\n";
  section(out, "box", {{"size", list(s.box)}});
  if (const auto& g = s.grains)
    section(out, "grains",
            {{"count", std::to_string(g->count)},
             {"radius", format_number(g->radius)},
             {"polydispersity", format_number(g->polydispersity)},
             {"form", quoted(form_names[static_cast<int>(g->form)])},
             {"placement", quoted(g->placement)},
             {"temperature", format_number(g->temperature)},
             {"growth_rate", format_number(g->growth_rate)}});
  if (!s.state_file.empty()) {  // the path, not the grains it holds
    std::ostringstream file;
    file << toml::value<std::string>(s.state_file);  // quoted and escaped
    section(out, "state", {{"file", file.str()}});
  } else {
    for (const auto& g : s.grain_list)
      out << "\n[[grain]]\nposition = " << list(g.position) << "\nvelocity = " << list(g.velocity)
          << "\nradius = " << format_number(g.radius) << "\n";
  }
  if (s.has_gravity)
    section(out, "gravity",
            {{"g", format_number(s.g)},
             {"sleep_speed", format_number(s.sleep_speed)},
             {"wake_speed", format_number(s.wake_speed)}});
  section(out, "restitution", law_entries(s.restitution));
  wall(out, "x", s.walls[0][0]);
  if (s.walls[1][0].kind == WallKind::periodic) {
    wall(out, "y", s.walls[1][0]);
  } else {
    wall(out, "bottom", s.walls[1][0]);
    wall(out, "top", s.walls[1][1]);
  }
  if (s.dimension == 3) wall(out, "z", s.walls[2][0]);
  const RunSpec& r = s.run;
  section(out, "run",
          {{"warmup", format_number(r.warmup)},
           {"duration", format_number(r.duration)},
           {"seed", std::to_string(r.seed)},
           {"rebase_every", format_number(r.rebase_every)},
           {"shell", format_number(r.shell)},
           {"drift", r.drift ? "true" : "false"},
           {"progress_every", format_number(r.progress_every)},
           {"overlap_tolerance", format_number(r.overlap_tolerance)},
           {"stall_rate", format_number(r.stall_rate)},
           {"stall_window", format_number(r.stall_window)}});
  section(out, "output", {{"collision_log", s.output.collision_log ? "true" : "false"}});
  if (s.checkpoint_every)
    section(out, "checkpoint", {{"every", format_number(*s.checkpoint_every)}});
  observe(out, s.observe);
  return out.str();
}

}  // namespace chute
